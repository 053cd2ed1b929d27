#!/usr/bin/env bash
# The test suite on a fresh Debian 12 machine: installs what is missing, then runs every test once,
# in one of two builds (labels: tests/CMakeLists.txt):
#   1. build/ (Release, scripts/build.sh): the tests labelled slow, heavy, golden and farm (the
#      physics at full table resolution, the golden frames' bytes, the render-farm scripts);
#   2. build-asan/ (ASan + UBSan, scripts/test-sanitize.sh): every other test, seeded with the
#      tables the first suite computed;
#   3. scripts/check-lane-widths.sh: the two builds' frames (eight lanes and four) byte for byte.
# This is what CI runs (.ci/run). By hand:
#   scripts/test.sh --release [ctest arguments]   every test in build/ only, e.g. -LE slow
set -euo pipefail
cd "$(dirname "$0")/.."
release_only=0
if [[ "${1:-}" == "--release" ]]; then
  release_only=1
  shift
fi
scripts/install-deps.sh
scripts/build.sh
if ((release_only)); then
  cd build && exec ctest --output-on-failure -j"$(nproc)" "$@"
fi
start=$(date +%s)
(cd build && ctest --output-on-failure -j"$(nproc)" -L "$(cat release-test-labels)" "$@")
release=$(date +%s)
./scripts/test-sanitize.sh "$@"
sanitized=$(date +%s)
./scripts/check-lane-widths.sh
echo "test.sh: Release suite $((release - start)) s, sanitizer build and suite $((sanitized - release)) s, lane widths $(($(date +%s) - sanitized)) s"
