#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds the Release executable
# alone into build/ (the tests and benchmarks are scripts/test.sh's), renders the default scene
# configs/scenes/demo.yaml into out/demo/ (EXR, PNG, fps.csv, run.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_TARGETS=skyrender scripts/build.sh
start_ms=$(($(date +%s%N) / 1000000))
build/skyrender render configs/scenes/demo.yaml --out out/demo "$@"
end_ms=$(($(date +%s%N) / 1000000))
echo "demo: $(ls out/demo/*.png 2>/dev/null | wc -l) frames in out/demo/ (render wall time $(((end_ms - start_ms) / 1000)) s; per-frame times in out/demo/fps.csv)"
