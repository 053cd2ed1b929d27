#!/usr/bin/env bash
# Preview videos of rendered sequences (docs/bench.md, "Preview videos").
#
#   scripts/preview.sh [--fps N] DIR [OUT.mp4]
#       DIR/frame_*.png (a `skyrender render` output folder) -> OUT.mp4 (default DIR/preview.mp4)
#   scripts/preview.sh [--fps N] --side-by-side OUT.mp4 DIR1 DIR2 [DIR3 ...]
#       the same flight rendered by several models (one folder each), side by side, each labelled
#       with its model (run.json "model", else the folder name) when ffmpeg has drawtext
#   scripts/preview.sh [--frame N] --still OUT.png DIR1 [DIR2 ...]
#       one frame (default: the middle one) of each folder, labelled, in rows of three, as a
#       256-colour PNG: the README's stills of the demo and of the models side by side
#   scripts/preview.sh [--width W] --sheet OUT.png DIR
#       a contact sheet of one sequence: its first, middle and last frames in a row, each W pixels
#       wide (default 480), labelled with its flight time and the observer's altitude (from the
#       frame's EXR, else its number), as a 256-colour PNG (scripts/demo.sh, the README's sheet)
#
# H.264 (libx264, yuv420p, CRF 18), at the sequence's frame rate: --fps, else run.json's "fps"
# (or "flight_fps"), else 24. Frames are taken in name order, so ranges and shards with gaps play
# as one clip. The video is written under a temporary name and renamed when complete.
# ffmpeg comes from Debian's packages and is installed (apt-get) when missing.
set -euo pipefail

usage() {
  sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
die() {
  echo "preview.sh: $*" >&2
  exit 2
}

ensure_ffmpeg() {
  command -v ffmpeg > /dev/null 2>&1 && return
  echo "preview.sh: ffmpeg is missing; installing Debian's package" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq ffmpeg > /dev/null
}

# run.json value of a key (string or number), empty when absent.
run_json() {
  local dir="$1" key="$2"
  [ -f "$dir/run.json" ] || return 0
  python3 -c 'import json, sys
try:
    v = json.load(open(sys.argv[1])).get(sys.argv[2], "")
except ValueError:
    v = ""
print(v)' "$dir/run.json" "$key"
}

sequence_fps() {
  local dir="$1" v
  [ -n "$FPS" ] && { echo "$FPS"; return; }
  v="$(run_json "$dir" fps)"
  [ -z "$v" ] && v="$(run_json "$dir" flight_fps)"
  echo "${v:-24}"
}

check_frames() {
  local dir="$1"
  [ -d "$dir" ] || die "$dir: no such folder"
  compgen -G "$dir/frame_*.png" > /dev/null || die "$dir: no frame_*.png (render with PNG output: output.formats [png])"
}

FPS=""
FRAME=""
SIDE=0
STILL=0
SHEET=0
WIDTH=480
ARGS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --fps) [ $# -ge 2 ] || usage; FPS="$2"; shift 2 ;;
    --side-by-side) SIDE=1; shift ;;
    --still) STILL=1; shift ;;
    --sheet) SHEET=1; shift ;;
    --width) [ $# -ge 2 ] || usage; WIDTH="$2"; shift 2 ;;
    --frame) [ $# -ge 2 ] || usage; FRAME="$2"; shift 2 ;;
    -h|--help) usage ;;
    -*) die "unknown option $1" ;;
    *) ARGS+=("$1"); shift ;;
  esac
done
if [ -n "$FPS" ] && ! [[ "$FPS" =~ ^[0-9]+([.][0-9]+)?$ ]]; then die "--fps $FPS: expected a positive number"; fi

[ $((SIDE + STILL + SHEET)) -le 1 ] || die "give one of --side-by-side, --still and --sheet"
if ! [[ "$WIDTH" =~ ^[1-9][0-9]*$ ]] || [ "$WIDTH" -gt 4096 ]; then die "--width $WIDTH: expected a number of pixels, 1..4096"; fi
if [ -n "$FRAME" ] && ! [[ "$FRAME" =~ ^[0-9]+$ ]]; then die "--frame $FRAME: expected a frame number"; fi

# "[i:v]...[vi];" label chain of panel i: even height, the model's name when drawtext exists.
label_chain() {
  local i="$1" d="$2" label chain
  label="$(run_json "$d" model)"
  [ -z "$label" ] && label="$(basename "$d")"
  chain="[$i:v]scale=-2:trunc(ih/2)*2"
  if [ "$drawtext" -eq 1 ]; then
    label="${label//:/\\:}"
    chain+=",drawtext=${font}text='${label//\'/}':x=10:y=10:fontsize=h/18:fontcolor=white:box=1:boxcolor=black@0.5:boxborderw=6"
  fi
  echo "$chain[v$i];"
}

find_drawtext() {
  drawtext=0
  # (not `ffmpeg | grep -q`: grep's early exit would fail the pipeline under pipefail)
  local filters
  filters="$(ffmpeg -hide_banner -filters 2> /dev/null || true)"
  [[ "$filters" == *" drawtext "* ]] && drawtext=1
  font=""
  for f in /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf /usr/share/fonts/TTF/DejaVuSans.ttf; do
    [ -f "$f" ] && { font="fontfile=$f:"; break; }
  done
  [ "$drawtext" -eq 0 ] && echo "preview.sh: this ffmpeg has no drawtext filter: panels are not labelled" >&2
  return 0
}

# The label of a frame of a sheet: "t = T s, A km" from its EXR's metadata, else "frame N".
sheet_label() {
  local png="$1" exr info t alt
  exr="${png%.png}.exr"
  if [ -f "$exr" ] && command -v oiiotool > /dev/null 2>&1; then
    info="$(oiiotool --info -v "$exr" 2> /dev/null || true)"
    t="$(sed -n 's/^ *skyrender:time_s: *//p' <<< "$info")"
    alt="$(sed -n 's/^ *skyrender:observer_altitude_m: *//p' <<< "$info")"
    if [ -n "$t" ] && [ -n "$alt" ]; then
      LC_ALL=C printf 't = %.1f s, %.1f km' "$t" "$(LC_ALL=C awk -v a="$alt" 'BEGIN { print a / 1000 }')"
      return
    fi
  fi
  local n="${png##*frame_}"
  n="${n%.png}"
  echo "frame $((10#$n))"
}

if [ "$SHEET" -eq 1 ]; then
  [ ${#ARGS[@]} -eq 2 ] || usage
  OUT="${ARGS[0]}"
  DIR="${ARGS[1]%/}"
  check_frames "$DIR"
  ensure_ffmpeg
  find_drawtext
  frames=("$DIR"/frame_*.png)
  last=$((${#frames[@]} - 1))
  picks=(0 $((last / 2)) "$last")
  inputs=()
  filter=""
  for i in 0 1 2; do
    f="${frames[${picks[$i]}]}"
    inputs+=(-i "$f")
    filter+="[$i:v]scale=$WIDTH:-2"
    if [ "$drawtext" -eq 1 ]; then
      label="$(sheet_label "$f")"
      filter+=",drawtext=${font}text='${label//:/\\:}':x=8:y=8:fontsize=h/14:fontcolor=white:box=1:boxcolor=black@0.5:boxborderw=5"
    fi
    filter+="[v$i];"
  done
  filter+="[v0][v1][v2]hstack=inputs=3,split[g1][g2];[g1]palettegen=max_colors=256[pal];[g2][pal]paletteuse=dither=sierra2_4a[out]"
  tmp="$(dirname "$OUT")/.$(basename "$OUT").tmp-$$.png"
  trap 'rm -f "$tmp"' EXIT
  ffmpeg -hide_banner -loglevel error -y "${inputs[@]}" -filter_complex "$filter" -map "[out]" -frames:v 1 "$tmp"
  mv -f "$tmp" "$OUT"
  trap - EXIT
  echo "preview.sh: $OUT (frames ${picks[*]} of $DIR)"
  exit 0
fi

if [ "$STILL" -eq 1 ]; then
  [ ${#ARGS[@]} -ge 2 ] || usage
  OUT="${ARGS[0]}"
  DIRS=("${ARGS[@]:1}")
  for d in "${DIRS[@]}"; do check_frames "${d%/}"; done
  ensure_ffmpeg
  find_drawtext
  first=(${DIRS[0]%/}/frame_*.png)
  if [ -n "$FRAME" ]; then name="$(printf 'frame_%05d.png' "$FRAME")"; else name="$(basename "${first[$(( ${#first[@]} / 2 ))]}")"; fi
  inputs=()
  filter=""
  n=${#DIRS[@]}
  for i in "${!DIRS[@]}"; do
    d="${DIRS[$i]%/}"
    [ -f "$d/$name" ] || die "$d/$name: no such frame"
    inputs+=(-i "$d/$name")
    filter+="$(label_chain "$i" "$d")"
  done
  # Rows of up to three panels (all the same size: one flight, one resolution).
  cols=$(( n < 3 ? n : 3 ))
  rows=$(( (n + cols - 1) / cols ))
  if [ "$n" -eq 1 ]; then
    filter+="[v0]null[grid]"
  else
    layout=""
    for i in $(seq 0 $(( n - 1 ))); do
      x=$(( i % cols )); y=$(( i / cols ))
      xs="0"; for k in $(seq 1 "$x"); do xs="${xs}+w0"; done
      ys="0"; for k in $(seq 1 "$y"); do ys="${ys}+h0"; done
      layout+="${layout:+|}${xs#0+}_${ys#0+}"
      filter+="[v$i]"
    done
    filter+="xstack=inputs=$n:layout=$layout:fill=black[grid]"
  fi
  # A 256-colour palette with dithering: a third of the bytes of an RGB PNG, for the repo's docs.
  filter+=";[grid]split[g1][g2];[g1]palettegen=max_colors=256[pal];[g2][pal]paletteuse=dither=sierra2_4a[out]"
  tmp="$(dirname "$OUT")/.$(basename "$OUT").tmp-$$.png"
  trap 'rm -f "$tmp"' EXIT
  ffmpeg -hide_banner -loglevel error -y "${inputs[@]}" -filter_complex "$filter" -map "[out]" -frames:v 1 "$tmp"
  mv -f "$tmp" "$OUT"
  trap - EXIT
  echo "preview.sh: $OUT ($name of $n folders, $rows row(s))"
  exit 0
fi

X264=(-c:v libx264 -pix_fmt yuv420p -crf 18 -preset medium -movflags +faststart)

if [ "$SIDE" -eq 0 ]; then
  [ ${#ARGS[@]} -ge 1 ] && [ ${#ARGS[@]} -le 2 ] || usage
  DIR="${ARGS[0]%/}"
  OUT="${ARGS[1]:-$DIR/preview.mp4}"
  check_frames "$DIR"
  ensure_ffmpeg
  fps="$(sequence_fps "$DIR")"
  tmp="$(dirname "$OUT")/.$(basename "$OUT").tmp-$$.mp4"
  trap 'rm -f "$tmp"' EXIT
  # Even dimensions for yuv420p.
  ffmpeg -hide_banner -loglevel error -y -framerate "$fps" -pattern_type glob -i "$DIR/frame_*.png" \
    -vf "scale=trunc(iw/2)*2:trunc(ih/2)*2" "${X264[@]}" -r "$fps" "$tmp"
  mv -f "$tmp" "$OUT"
  trap - EXIT
  echo "preview.sh: $OUT ($(ls "$DIR"/frame_*.png | wc -l) frames at $fps fps)"
  exit 0
fi

[ ${#ARGS[@]} -ge 3 ] || usage
OUT="${ARGS[0]}"
DIRS=("${ARGS[@]:1}")
for d in "${DIRS[@]}"; do check_frames "${d%/}"; done
ensure_ffmpeg
fps="$(sequence_fps "${DIRS[0]%/}")"
find_drawtext
inputs=()
filter=""
labels=""
n=${#DIRS[@]}
for i in "${!DIRS[@]}"; do
  d="${DIRS[$i]%/}"
  inputs+=(-framerate "$fps" -pattern_type glob -i "$d/frame_*.png")
  filter+="$(label_chain "$i" "$d")"
  labels+="[v$i]"
done
filter+="${labels}hstack=inputs=$n:shortest=1,scale=trunc(iw/2)*2:trunc(ih/2)*2[out]"
tmp="$(dirname "$OUT")/.$(basename "$OUT").tmp-$$.mp4"
trap 'rm -f "$tmp"' EXIT
ffmpeg -hide_banner -loglevel error -y "${inputs[@]}" -filter_complex "$filter" -map "[out]" "${X264[@]}" -r "$fps" "$tmp"
mv -f "$tmp" "$OUT"
trap - EXIT
echo "preview.sh: $OUT ($n panels at $fps fps)"
