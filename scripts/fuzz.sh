#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, AddressSanitizer and UBSan into
# build-fuzz/, and fuzzes each for SECONDS (default 60) from the kept corpus:
#   scripts/fuzz.sh [SECONDS] [--update-corpus]
# Needs clang and its runtime: apt-get install -y clang libclang-rt-14-dev (Debian 12).
# Inputs that crash land in build-fuzz/artifacts/<target>/; keep each one as a test in
# tests/bad-inputs/fuzz-crashes/<target>/ (replayed by ctest: fuzz_replay_<target>).
# --update-corpus merges the new coverage into tests/fuzz/corpus/<target>/ (libFuzzer -merge=1).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
update_corpus=0
[[ "${2:-}" == "--update-corpus" ]] && update_corpus=1
build="$root/build-fuzz"
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install -y clang libclang-rt-14-dev)" >&2; exit 2; }
# Every library the targets link is instrumented for coverage (fuzzer-no-link) and sanitized.
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DSKYRENDER_FUZZ=ON -DSKYRENDER_BENCHMARKS=OFF >/dev/null
targets=(scene_loader lut_file measured_sky)
cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]/%/_fuzzer}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t" artifacts="$build/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  dict=()
  [[ -f "$root/tests/fuzz/${t%%_*}.dict" ]] && dict=(-dict="$root/tests/fuzz/${t%%_*}.dict")
  echo "fuzz.sh: $t for $seconds s"
  # -timeout: an input that takes over 5 s is a hang; -rss_limit_mb: 1 GB for a 4 KB input is a bug.
  # Fork mode goes on after a crash, hang or OOM (each is saved in $artifacts), so that one known
  # bug does not end the run.
  "$build/tests/fuzz/${t}_fuzzer" "$work" "$root/tests/fuzz/corpus/$t" "${dict[@]}" -max_total_time="$seconds" \
    -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -timeout=5 -rss_limit_mb=1024 -max_len=4096 -artifact_prefix="$artifacts/" \
    2>"$build/$t.log" || status=1
  # The last progress line: total executions, coverage, corpus; then what was found.
  grep -E "^#[0-9]+" "$build/$t.log" | tail -n 1 | sed "s/^/  $t /"
  grep -E "^INFO: fuzzed for|crash|timeout|oom" "$build/$t.log" | grep -v "^INFO: -" | tail -n 5 | sed "s/^/  $t | /"
  if ls "$artifacts"/* >/dev/null 2>&1; then
    echo "fuzz.sh: $t: crashing inputs in $artifacts (stack in $build/$t.log)"
    status=1
  fi
  if [[ $update_corpus -eq 1 ]]; then
    "$build/tests/fuzz/${t}_fuzzer" -merge=1 "$root/tests/fuzz/corpus/$t" "$work" -max_len=4096 2>/dev/null
  fi
done
exit $status
