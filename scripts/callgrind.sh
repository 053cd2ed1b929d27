#!/usr/bin/env bash
# Instruction counts of the per-frame kernels with valgrind's callgrind: stable on a noisy machine
# where times are not. For each model, the instructions executed inside FrameRenderer::render
# (ray cast + shade, one thread) for FRAMES frames of configs/bench/frame.yaml at WxH, and their
# ratio to `none`. The model's set-up (tables, the frame's prepare) runs before the counted frames.
#   scripts/callgrind.sh [FRAMES=2] [W=320] [H=180] [MODELS...]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-2}; w=${2:-320}; h=${3:-180}; shift $(( $# > 3 ? 3 : $# )) || true
models=("$@")
[ ${#models[@]} -eq 0 ] && models=(none hoffman-preetham nielsen preetham thesis reference)
command -v valgrind >/dev/null || scripts/install-deps.sh valgrind
[ -x build/bench/frame_instructions ] || scripts/build.sh >/dev/null
# Warm the reference solver's table cache so that no run counts its precomputation.
build/bench/frame_instructions none 1 8 8 >/dev/null
out=$(mktemp -d)
base=""
printf '%-18s %16s %12s %10s\n' model instructions per_pixel ratio
for m in "${models[@]}"; do
  valgrind --tool=callgrind --callgrind-out-file="$out/$m.cg" '--toggle-collect=skyrender::FrameRenderer::render*' \
    build/bench/frame_instructions "$m" "$frames" "$w" "$h" >/dev/null 2>"$out/$m.log" || { echo "$m: failed (see $out/$m.log)"; continue; }
  ir=$(grep -E '^summary:|^totals:' "$out/$m.cg" | head -1 | awk '{print $2}')
  [ -z "$base" ] && base=$ir
  awk -v m="$m" -v ir="$ir" -v b="$base" -v px=$((w * h * frames)) 'BEGIN{printf "%-18s %16d %12.1f %10.3f\n", m, ir, ir/px, ir/b}'
done
rm -rf "$out"
