#!/usr/bin/env bash
# The models' kernels give the same bits four lanes wide (SSE2) and eight lanes wide (AVX2): render
# the golden scene tests/golden/scenes/low_sun.yaml (terrain, sky and a low sun; small terrain, so
# that the set-up stays cheap under the sanitizers) at 320x180 with five models in build/
# (Release; eight lanes where the machine has AVX2) and in build-asan/ (scripts/test-sanitize.sh:
# four lanes) and compare the files byte for byte. Run after both suites (.ci/run). Exit 1 on a
# difference. `precomputed` too: its tables for the scene's atmosphere are the golden test's, read
# from the Release suite's model cache (build/tests/model-cache; computed there when missing), so
# that the sanitizer build only reads them.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
status=0
export XDG_CACHE_HOME="$root/build/tests/model-cache"
for model in thesis nielsen preetham hoffman-preetham precomputed; do
  for build in build build-asan; do
    ASAN_OPTIONS=detect_leaks=0 "$root/$build/skyrender" render "$root/tests/golden/scenes/low_sun.yaml" \
      --width 320 --height 180 --model "$model" --out "$out/$build-$model" >"$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }
  done
  for file in frame_00000.exr frame_00000.png; do
    if cmp -s "$out/build-$model/$file" "$out/build-asan-$model/$file"; then
      echo "check-lane-widths: $model $file: the same bytes"
    else
      echo "check-lane-widths: $model $file: DIFFERS between build/ and build-asan/" >&2
      status=1
    fi
  done
done
exit $status
