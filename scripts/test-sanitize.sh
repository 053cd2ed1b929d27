#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (SKYRENDER_SANITIZE in the
# top CMakeLists), in build-asan/, at -O1 -g1 (line tables: stacks have file and line; the build
# takes half the CPU of -O2 -g, docs/pipeline.md "Sanitizers and the two suites"):
#   scripts/test-sanitize.sh [extra ctest arguments]
# Every test but those of the Release build's labels (slow, heavy, golden, farm:
# tests/CMakeLists.txt), which are neither built nor run here. Any report aborts the test that
# triggered it (-fno-sanitize-recover=undefined, ASan aborts by default), so the suite fails.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-asan"
jobs="${JOBS:-2}"
start=$(date +%s)
# SKYRENDER_CMAKE_ARGS: extra configure arguments (e.g. a compiler). The models' kernels are built
# four-lane (SSE2, SKYRENDER_AVX2=OFF) here, so that between this suite and the Release one (eight
# lanes where the machine has AVX2) both lane widths are tested.
# ccache as in scripts/build.sh (a rebuild of sources compiled before is a cache hit).
launcher=()
if [[ -z "${SKYRENDER_NO_CCACHE:-}" ]] && command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DSKYRENDER_SANITIZE=ON -DSKYRENDER_BENCHMARKS=OFF -DSKYRENDER_AVX2=OFF "${launcher[@]}" ${SKYRENDER_CMAKE_ARGS:-}
cmake --build "$build" -j "$jobs"
built=$(date +%s)
# The reference tables of the pipeline tests' scenes (their shared lighting and the reference
# renders), computed by the Release suite when it ran first (scripts/test.sh): under the
# sanitizers each atmosphere's full-resolution tables take minutes (175 s at -O2 for the ground
# golden scene). They are data (as scripts/check-lane-widths.sh's two builds share the default
# cache's tables); the table computation itself runs under the sanitizers in sky_reference_tests
# and shade_tests (their own caches, not seeded), the cache's reading and writing here.
release_cache="$root/build/tests/model-cache"
if [[ -d "$release_cache" ]]; then
  mkdir -p "$build/tests/model-cache"
  # Hard links where the file system allows (the tables are written atomically, by rename: a
  # table written here replaces the link, never the Release suite's file), a copy otherwise.
  cp -alf "$release_cache/." "$build/tests/model-cache/" 2>/dev/null || cp -a "$release_cache/." "$build/tests/model-cache/"
fi
# detect_leaks: the tests own every allocation; halt_on_error: a report fails the test.
# Suppressed: OIIO 2.4's PNG reader leaks the 31-byte error string of ImageInput::geterror when
# libpng longjmps out of a truncated file (third party; seen on every truncated PNG).
cat >"$build/lsan.supp" <<'SUPP'
leak:OpenImageIO_v2_4::ImageInput::geterror
SUPP
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$build/lsan.supp:print_suppressions=0}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
(cd "$build" && ctest --output-on-failure -j "$jobs" "$@") || status=$?
end=$(date +%s)
echo "test-sanitize.sh: build $((built - start)) s, tests $((end - built)) s, exit $status"
exit $status
