#!/bin/sh
# Renders, on your machine, pictures of segment_teeth's results on real scans: the best, a median
# and the worst labelled scan of an evaluation folder (by TSA_binary), each as its labels and as
# an error map (evaluate_segmentation --errors), its features, arch and spokes (detect_teeth
# --arch-view) and its chosen isoloops on the field (segment_teeth --field-lines), and the unlabelled plaster casts of
# ../shared/data/real/swayfreeda_dentalmeshproject. The scans' licences do not allow putting
# these pictures in the repository: they go to OUT_DIR (default build/real_scan_figures).
#
#   scripts/render_real_scans.sh [EVAL_DIR [BUILD_DIR [OUT_DIR]]]
#
# Needs f3d and xvfb-run (Debian: f3d xvfb) and a build with the examples.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
eval_dir=${1:-${DENTAL_SEGMENTATION_EVAL_DIR:-$here/../shared/data/eval}}
build=${2:-$here/build}
out=${3:-$build/real_scan_figures}
casts=${DENTAL_SEGMENTATION_CASTS_DIR:-$here/../shared/data/real/swayfreeda_dentalmeshproject}
bin=$build/examples/Dental_segmentation
for tool in f3d xvfb-run; do
  command -v $tool >/dev/null || { echo "render_real_scans: $tool is missing (apt-get install f3d xvfb)" >&2; exit 2; }
done
mkdir -p "$out"

# renders $1 to $2 looking down the occlusal direction found by segment_teeth (its output $3)
render() {
  frame=$(grep '^occlusal frame:' "$3" | sed 's/[^-0-9. ]//g' | tr -s ' ')
  set -- "$1" "$2" $frame
  ox=$3; oy=$4; oz=$5; ux=$6; uy=$7; uz=$8; ax=${12}; ay=${13}; az=${14}
  camera=$(awk -v ox="$ox" -v oy="$oy" -v oz="$oz" -v ux="$ux" -v uy="$uy" -v uz="$uz" \
    'BEGIN { printf "%f,%f,%f", ox + 95 * ux, oy + 95 * uy, oz + 95 * uz }')
  LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a f3d "$1" --output "$2" --resolution 800,650 --scalars=${SCALARS:-RGB} --comp=-2 \
    --camera-position="$camera" --camera-focal-point="$ox,$oy,$oz" --camera-view-up="$ax,$ay,$az" \
    ${CELLS:-} >/dev/null 2>&1
  echo "wrote $2"
}

if [ -d "$eval_dir" ]; then
  "$here/scripts/evaluate_real_scans.sh" "$eval_dir" "$build" "$out/predictions" > "$out/table.txt"
  # the per-file rows (name, ..., TSA in column 8), sorted by TSA
  rows=$(awk 'NF == 12 && $1 ~ /\.ply$/ {print $8, $1}' "$out/table.txt" | sort -n)
  n=$(echo "$rows" | wc -l)
  worst=$(echo "$rows" | head -1 | cut -d' ' -f2)
  median=$(echo "$rows" | sed -n "$(( (n + 1) / 2 ))p" | cut -d' ' -f2)
  best=$(echo "$rows" | tail -1 | cut -d' ' -f2)
  for which in best median worst; do
    eval scan=\$$which
    "$bin/segment_teeth" "$eval_dir/$scan" -o "$out/$which.ply" > "$out/$which.txt" 2>/dev/null
    "$bin/evaluate_segmentation" "$eval_dir/$scan" "$out/$which.ply" --errors "$out/${which}_errors.ply" >/dev/null
    echo "$which: $scan ($(grep 'against' "$out/$which.txt"))"
    render "$out/$which.ply" "$out/real_$which.png" "$out/$which.txt"
    CELLS=--cells render "$out/${which}_errors.ply" "$out/real_${which}_errors.png" "$out/$which.txt"
    # steps 1-2 (features, arch, spokes, seeds: false features on the gingiva show here) and the
    # chosen isoloops on the field
    "$bin/detect_teeth" "$eval_dir/$scan" --aligned --arch-view "$out/${which}_arch.ply" >/dev/null 2>&1 &&
      LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a f3d "$out/${which}_arch.ply" --output "$out/real_${which}_arch.png" \
        --resolution 800,650 --up=+Y --scalars=RGBA --comp=-2 --camera-position=0,-22,125 \
        --camera-focal-point=0,-22,0 >/dev/null 2>&1 && echo "wrote $out/real_${which}_arch.png"
    "$bin/segment_teeth" "$eval_dir/$scan" --field "$out/${which}_isoloops.ply" --field-lines isoloops --quiet &&
      SCALARS=RGBA render "$out/${which}_isoloops.ply" "$out/real_${which}_isoloops.png" "$out/$which.txt"
  done
else
  echo "render_real_scans: no evaluation folder at $eval_dir; only the casts"
fi
if [ -d "$casts" ]; then
  k=0
  for cast in "$casts"/*.obj "$casts"/*.stl "$casts"/*.ply; do
    [ -f "$cast" ] || continue
    k=$((k + 1))
    "$bin/segment_teeth" "$cast" -o "$out/cast_$k.ply" > "$out/cast_$k.txt" 2>/dev/null
    echo "cast $k: $(basename "$cast"): $(head -1 "$out/cast_$k.txt")"
    render "$out/cast_$k.ply" "$out/cast_$k.png" "$out/cast_$k.txt"
  done
fi
