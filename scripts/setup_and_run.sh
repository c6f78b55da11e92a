#!/usr/bin/env bash
# Command 1 of the README: installs what is missing, builds the examples, and runs the main job:
# generate the built-in example jaw (labels and colours, in out/) and segment it (segment_teeth:
# labelled PLY, Teeth3DS-style JSON, the harmonic field), printing the per-stage times and the
# scores against the generator's labels.

set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash scripts/install_dependencies.sh
build=${DENTAL_SEGMENTATION_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDENTAL_SEGMENTATION_BUILD_TESTS=OFF >/dev/null
targets="make_synthetic_jaw evaluate_segmentation segment_teeth"
# the demo too, when Qt5 and CGAL_Qt5 were found (install_dependencies.sh installs them)
# (grep reads the whole list: with -q it would stop at the match, make would die of the closed
# pipe, and pipefail would call the target missing)
if cmake --build "$build" --target help | grep "Dental_segmentation_demo$" >/dev/null; then
  targets="$targets Dental_segmentation_demo"
fi
cmake --build "$build" -j"$(nproc)" --target $targets
mkdir -p out
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o out/example_jaw.ply --json out/example_jaw.json \
  --faces 100000 --seed 1 "$@"
"$build"/examples/Dental_segmentation/segment_teeth out/example_jaw.ply -o out/example_jaw_segmented.ply \
  --json out/example_jaw_segmented.json --field out/example_jaw_field.ply
demo="$build"/demo/Dental_segmentation/Dental_segmentation_demo
if [ -x "$demo" ] && command -v xvfb-run >/dev/null; then
  # the demo's occlusal view of the segmented jaw, as a picture
  # (an X authority file of its own: xvfb-run's temporary one is sometimes not removed under load,
  # and xvfb-run then fails)
  xvfb-run -a -f "$build"/xvfb.xauthority -s "-screen 0 1280x1024x24" "$demo" out/example_jaw.ply \
    --screenshot out/example_jaw_demo.png 2>/dev/null
  echo "setup_and_run: the demo: $demo out/example_jaw.ply (Shift + click to correct)"
fi
echo "setup_and_run: view them with e.g.  f3d out/example_jaw_segmented.ply --scalars=RGB --comp=-2 --up=+Z"
