#!/bin/sh
# segment_teeth on six generated jaws in random poses (upper and lower, intraoral and plaster,
# 30k faces), each scored against the generator's labels: the README's "generated jaws" row.
#
#   scripts/evaluate_generated_jaws.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build}/examples/Dental_segmentation
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for s in 1 2 3 4 5 6; do
  if [ $((s % 2)) = 1 ]; then jaw=upper; else jaw=lower; fi
  if [ "$s" -gt 3 ]; then style=plaster; else style=intraoral; fi
  "$bin/make_synthetic_jaw" -o "$tmp/jaw.ply" --faces 30000 --seed "$s" --jaw $jaw --style $style --random-pose >/dev/null
  echo "seed $s, $jaw $style: $("$bin/segment_teeth" "$tmp/jaw.ply" -o "$tmp/out.ply" 2>/dev/null | grep 'against')"
done
