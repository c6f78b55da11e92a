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
cmake --build "$build" -j"$(nproc)" --target make_synthetic_jaw evaluate_segmentation segment_teeth
mkdir -p out
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o out/example_jaw.ply --json out/example_jaw.json \
  --faces 100000 --seed 1 "$@"
"$build"/examples/Dental_segmentation/segment_teeth out/example_jaw.ply -o out/example_jaw_segmented.ply \
  --json out/example_jaw_segmented.json --field out/example_jaw_field.ply
echo "setup_and_run: view them with e.g.  f3d out/example_jaw_segmented.ply --scalars=RGB --comp=-2 --up=+Z"
