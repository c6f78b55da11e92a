#!/usr/bin/env bash
# Command 1 of the README: installs what is missing, builds the examples, and runs the main job:
# generate the built-in example jaw (labels and colours, in out/), then steps 1-3 of the method on
# it: its tooth seeds (detect_teeth) and its gingiva cut (cut_gingiva).

set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash scripts/install_dependencies.sh
build=${DENTAL_SEGMENTATION_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDENTAL_SEGMENTATION_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target make_synthetic_jaw evaluate_segmentation detect_teeth cut_gingiva
mkdir -p out
"$build"/examples/Dental_segmentation/make_synthetic_jaw -o out/example_jaw.ply --json out/example_jaw.json \
  --faces 100000 --seed 1 "$@"
# steps 1-3 of the method on it (the isoloops and segment_teeth are not written yet)
"$build"/examples/Dental_segmentation/detect_teeth out/example_jaw.ply out/example_jaw_seeds.ply
{ "$build"/examples/Dental_segmentation/cut_gingiva out/example_jaw.ply out/example_jaw_cut.ply || [ $? -eq 3 ]; } | tail -2
echo "setup_and_run: view them with e.g.  f3d out/example_jaw.ply --scalars=RGB --comp=-2 --up=+Z"
