#!/usr/bin/env bash
# Configures and builds skyrender (Release) into build/ (or $BUILD_DIR). Extra arguments go to cmake.
# BUILD_TARGETS (space-separated) builds only those targets, e.g. BUILD_TARGETS=skyrender for the
# executable alone (scripts/demo.sh); by default everything (tests and benchmarks too).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
# ccache (installed by install-deps.sh) when present: a rebuild of sources compiled before, in this
# tree or in another clone on the machine (paths relative to the tree: CCACHE_BASEDIR), is a cache
# hit. A first build on a fresh machine is no faster. SKYRENDER_NO_CCACHE=1 turns it off.
launcher=()
if [[ -z "${SKYRENDER_NO_CCACHE:-}" ]] && command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} "${launcher[@]}" "$@" >/dev/null
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
