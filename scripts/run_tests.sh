#!/usr/bin/env bash
# Command 2 of the README (and CI): installs what is missing, builds everything, runs all tests.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash scripts/install_dependencies.sh
build=${DENTAL_SEGMENTATION_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDENTAL_SEGMENTATION_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 900
