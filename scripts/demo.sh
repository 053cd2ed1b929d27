#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds the Release executable
# alone into build/ (the tests and benchmarks are scripts/test.sh's), renders the default scene
# configs/scenes/demo.yaml into out/demo/ (EXR, PNG, fps.csv, run.json), then makes
# out/demo/preview.mp4 (H.264, 24 fps) and out/demo/contact_sheet.png (the first, middle and last
# frames in a row) with scripts/preview.sh; ffmpeg is installed after the render when missing, so
# that it does not delay the first frame. Extra arguments go to `skyrender render`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_TARGETS=skyrender scripts/build.sh
start_ms=$(($(date +%s%N) / 1000000))
build/skyrender render configs/scenes/demo.yaml --out out/demo "$@"
end_ms=$(($(date +%s%N) / 1000000))
echo "demo: $(ls out/demo/frame_*.png 2>/dev/null | wc -l) frames in out/demo/ (render wall time $(((end_ms - start_ms) / 1000)) s; per-frame times in out/demo/fps.csv)"
if ! compgen -G "out/demo/frame_*.png" >/dev/null; then
  echo "demo: no PNG frames (--formats without png): no preview" >&2
  exit 0
fi
scripts/install-deps.sh ffmpeg
scripts/preview.sh out/demo out/demo/preview.mp4
scripts/preview.sh --sheet out/demo/contact_sheet.png out/demo
