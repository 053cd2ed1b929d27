#!/usr/bin/env bash
# Regenerates the golden frames (tests/golden/frames/<scene>/<model>.{exr,png}, or <model>.refused
# for a model that refuses a scene) with a built skyrender, and prints the diff summary of every
# frame that changed, so that a change of look is a reviewed commit:
#   scripts/update_goldens.sh [path/to/skyrender]        (default: build/skyrender)
#   MODELS="thesis" scripts/update_goldens.sh ...         (only these models)
# Models: every model of the executable's registry (its --help; docs/spec/cli.md); a model this build cannot make (the thesis model without its
# shipped LUT) is recorded as refused with its message, and the golden test checks it still is.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/skyrender}"
[[ -x "$bin" ]] || { echo "update_goldens.sh: no executable $bin (build first, or pass its path)" >&2; exit 2; }
# Default: every model of the executable's registry, as its --help lists them (the one list).
read -r -a models <<<"${MODELS:-$("$bin" --help | awk '/^Models/ { listing = 1; next } /^$/ { listing = 0 } listing { print $1 }' | tr '\n' ' ')}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"   # fresh tables: the goldens do not depend on a stale cache
changed=0
for scene_file in "$root"/tests/golden/scenes/*.yaml; do
  scene="$(basename "$scene_file" .yaml)"
  golden_dir="$root/tests/golden/frames/$scene"
  mkdir -p "$golden_dir"
  for model in "${models[@]}"; do
    out="$work/$scene/$model"
    if "$bin" render "$scene_file" --model "$model" --out "$out" 2>"$work/err"; then
      rm -f "$golden_dir/$model.refused"
      for ext in exr png; do
        new="$out/frame_00000.$ext" old="$golden_dir/$model.$ext"
        if [[ -f "$old" ]] && cmp -s "$new" "$old"; then continue; fi
        if [[ -f "$old" ]]; then
          # The golden test's thresholds (tests/pipeline/golden_test.cpp): FAIL marks a change it catches.
          if [[ $ext == exr ]]; then thresholds=(--max-mean-de2000 0.1 --max-abs 0.001 --max-rel 0.01)
          else thresholds=(--max-mean-de2000 0.1 --max-abs 0.0079 --max-rel 0); fi
          echo "changed $scene/$model.$ext: $("$bin" diff "$new" "$old" "${thresholds[@]}" || true)"
        else
          echo "new     $scene/$model.$ext"
        fi
        cp "$new" "$old"
        changed=$((changed + 1))
      done
    else
      code=$?
      [[ $code -eq 2 ]] || { echo "update_goldens.sh: $scene / $model failed with exit $code:" >&2; cat "$work/err" >&2; exit 3; }
      # Keep the cause, not the machine's paths: drop the command prefix and leading "path: " parts.
      reason="$(head -n 1 "$work/err" | sed -E 's/^skyrender [a-z]+: //; s#^([^ ]*/[^ ]*: )+##')"
      if [[ ! -f "$golden_dir/$model.refused" || "$(cat "$golden_dir/$model.refused")" != "$reason" ]]; then
        echo "refused $scene/$model: $reason"
        changed=$((changed + 1))
      fi
      printf '%s\n' "$reason" >"$golden_dir/$model.refused"
      rm -f "$golden_dir/$model.exr" "$golden_dir/$model.png"
    fi
  done
done
echo "update_goldens.sh: $changed golden file(s) changed; review with git diff --stat tests/golden and commit"
