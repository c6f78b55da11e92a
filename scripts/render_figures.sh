#!/usr/bin/env bash
# Renders the doc's figures headless (Debian f3d + xvfb, installed when missing) from data the
# project generates itself. Usage: bash scripts/render_figures.sh [BUILD_DIR]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$top/build}
fig=$top/doc/Dental_segmentation/fig
mkdir -p "$fig"
for p in f3d xvfb; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need="${need:-} $p"
done
if [ -n "${need:-}" ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $need; fi
cmake --build "$build" --target make_synthetic_jaw harmonic_field_with_own_seeds detect_teeth cut_gingiva segment_teeth >/dev/null
tmp=$(mktemp -d)
render() { # IN OUT extra-f3d-options...
  local in=$1 out=$2; shift 2
  LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a f3d "$in" --output "$out" --resolution "${RESOLUTION:-900,600}" --up=+Z \
    --scalars=RGB --comp=-2 "$@" >/dev/null 2>&1
}
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/lower.ply" --faces 60000 --seed 1 >/dev/null
render "$tmp/lower.ply" "$fig/synthetic_lower_jaw.png" --camera-elevation-angle=50
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/plaster.ply" --faces 60000 --seed 2 \
  --style plaster --jaw upper --missing 15 --crowding 0.6 >/dev/null
render "$tmp/plaster.ply" "$fig/synthetic_upper_plaster_jaw.png" --camera-elevation-angle=-40
"$build"/examples/Dental_segmentation/harmonic_field_with_own_seeds "$tmp/field.ply" >/dev/null
render "$tmp/field.ply" "$fig/harmonic_field_concavity_aware.png" --camera-elevation-angle=50
"$build"/examples/Dental_segmentation/harmonic_field_with_own_seeds "$tmp/field_plain.ply" --plain >/dev/null
render "$tmp/field_plain.ply" "$fig/harmonic_field_cotangent.png" --camera-elevation-angle=50
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/seeded.ply" --faces 40000 --seed 5 \
  --crowding 0.8 --missing 35 --random-pose >/dev/null
# steps 1 and 2: seed patches, feature points, the arch and its spokes, seen from above in the arch's frame
"$build"/examples/Dental_segmentation/detect_teeth "$tmp/seeded.ply" --aligned --arch-view "$tmp/arch.ply" >/dev/null
RESOLUTION=900,750 render "$tmp/arch.ply" "$fig/tooth_arch_spokes.png" --up=+Y --scalars=RGBA \
  --camera-position=0,-23,112 --camera-focal-point=0,-23,0
# the gingiva cut: kept (label 1) and cut away (0), in the occlusal frame, from the side
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/cast.ply" --faces 60000 --seed 2 \
  --style plaster --jaw upper --missing 15 --crowding 0.6 --random-pose >/dev/null
"$build"/examples/Dental_segmentation/cut_gingiva "$tmp/cast.ply" "$tmp/cast_cut.ply" --aligned > "$tmp/cast_sweep.txt" || true
render "$tmp/cast_cut.ply" "$fig/gingiva_cut_plaster.png" --camera-position=0,-170,25 --camera-focal-point=0,0,-12
python3 "$top/scripts/plot_sweep_energy.py" "$fig/gingiva_sweep_energy.svg" < "$tmp/cast_sweep.txt"
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/open.ply" --faces 60000 --seed 3 --random-pose >/dev/null
"$build"/examples/Dental_segmentation/cut_gingiva "$tmp/open.ply" "$tmp/open_cut.ply" --aligned >/dev/null || true
render "$tmp/open_cut.ply" "$fig/gingiva_cut_intraoral.png" --camera-position=0,-170,25 --camera-focal-point=0,0,-12
# the whole method: segment_teeth's labels and its field on a generated lower jaw with crowding
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/whole.ply" --faces 60000 --seed 4 --crowding 0.5 >/dev/null
"$build"/examples/Dental_segmentation/segment_teeth "$tmp/whole.ply" -o "$tmp/whole_labels.ply" --field "$tmp/whole_field.ply" --quiet
render "$tmp/whole_labels.ply" "$fig/segment_teeth_synthetic.png" --camera-elevation-angle=50
render "$tmp/whole_field.ply" "$fig/segment_teeth_field.png" --camera-elevation-angle=50 --scalars=RGBA
# a close-up of the field's isolines and of the isoloops chosen around each tooth
"$build"/examples/Dental_segmentation/segment_teeth "$tmp/whole.ply" --field "$tmp/isolines.ply" --field-lines isolines --quiet
"$build"/examples/Dental_segmentation/segment_teeth "$tmp/whole.ply" --field "$tmp/isoloops.ply" --field-lines isoloops --quiet
for f in isolines isoloops; do
  render "$tmp/$f.ply" "$fig/segment_teeth_$f.png" --scalars=RGBA --camera-position=-40,-22,40 --camera-focal-point=-12,15,4
done
# orthodontic brackets: segment_teeth's labels on a generated lower jaw with a bracket on every crown
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o "$tmp/brackets.ply" --faces 60000 --seed 5 --crowding 0.4 --brackets >/dev/null
"$build"/examples/Dental_segmentation/segment_teeth "$tmp/brackets.ply" -o "$tmp/brackets_labels.ply" --quiet
render "$tmp/brackets_labels.ply" "$fig/segment_teeth_brackets.png" --camera-position=-30,-55,32 --camera-focal-point=0,5,10
rm -rf "$tmp"
echo "render_figures: wrote $(ls "$fig" | tr '\n' ' ')"
