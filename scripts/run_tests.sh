#!/usr/bin/env bash
# Command 2 of the README (and CI): installs what is missing, builds everything, runs all tests,
# then the fuzzer's short passes again under AddressSanitizer + UndefinedBehaviorSanitizer (a
# second build of the compiled library and the fuzzer only; set DENTAL_SEGMENTATION_SANITIZER_PASS=0
# to skip it).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash scripts/install_dependencies.sh
build=${DENTAL_SEGMENTATION_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDENTAL_SEGMENTATION_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j"$(nproc)"
(cd "$build" && ctest --output-on-failure -j"$(nproc)" --timeout 900)
if [ "${DENTAL_SEGMENTATION_SANITIZER_PASS:-1}" != 0 ]; then
  sanitize="$build-sanitize"
  # -O1, as the sanitizers' documentation advises: it also compiles faster than Release's -O3
  # no precompiled header: the fuzzer is its only user there
  cmake -S . -B "$sanitize" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
        -DDENTAL_SEGMENTATION_PRECOMPILED_HEADERS=OFF \
        -DDENTAL_SEGMENTATION_SANITIZE=ON -DDENTAL_SEGMENTATION_BUILD_TESTS=ON >/dev/null
  cmake --build "$sanitize" -j"$(nproc)" --target fuzz_dental_segmentation
  (cd "$sanitize" && ctest --output-on-failure -R '^fuzz_' -j"$(nproc)" --timeout 900)
fi
