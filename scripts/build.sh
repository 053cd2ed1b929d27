#!/usr/bin/env bash
# Configures and builds skyrender (Release) into build/ (or $BUILD_DIR). Extra arguments go to cmake.
# BUILD_TARGETS (space-separated) builds only those targets, e.g. BUILD_TARGETS=skyrender for the
# executable alone (scripts/demo.sh); by default everything (tests and benchmarks too).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} "$@" >/dev/null
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
