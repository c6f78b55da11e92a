#!/bin/sh
# Segments every labelled scan of an evaluation folder with segment_teeth and scores the results
# with evaluate_segmentation (TSA_binary, teeth found, missed, spurious, mean IoU, boundary error,
# per dataset and overall).
#
#   scripts/evaluate_real_scans.sh [EVAL_DIR [BUILD_DIR [OUT_DIR]]]
#
# EVAL_DIR defaults to $DENTAL_SEGMENTATION_EVAL_DIR, then ../shared/data/eval; BUILD_DIR to
# build; OUT_DIR (the predictions, and scores.json) to BUILD_DIR/evaluation. The scans are never
# copied into the repository. SEGMENT_TEETH_OPTIONS adds options to segment_teeth, e.g.
# SEGMENT_TEETH_OPTIONS="--refinement-band 0" for the isoloops alone. The FDI numbers are scored
# where the originals' tooth positions are found: EVAL_DIR/../real, or
# $DENTAL_SEGMENTATION_POSITIONS_DIR (for copies made elsewhere by scripts/perturb_scans.py).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
eval_dir=${1:-${DENTAL_SEGMENTATION_EVAL_DIR:-$here/../shared/data/eval}}
build=${2:-$here/build}
out=${3:-$build/evaluation}
bin=$build/examples/Dental_segmentation
if [ ! -d "$eval_dir" ]; then
  echo "evaluate_real_scans: no evaluation folder at $eval_dir (set DENTAL_SEGMENTATION_EVAL_DIR); nothing to do"
  exit 0
fi
for tool in segment_teeth evaluate_segmentation; do
  if [ ! -x "$bin/$tool" ]; then
    echo "evaluate_real_scans: $bin/$tool is missing: build the examples first" >&2
    exit 2
  fi
done
mkdir -p "$out"
failed=0
start=$(date +%s)
for scan in $(cd "$eval_dir" && find . -name '*.ply' | sort); do
  mkdir -p "$out/$(dirname "$scan")"
  # shellcheck disable=SC2086 # the options are words
  if ! "$bin/segment_teeth" "$eval_dir/$scan" -o "$out/$scan" --json "$out/${scan%.ply}.json" --quiet ${SEGMENT_TEETH_OPTIONS:-}; then
    echo "evaluate_real_scans: segment_teeth failed on $scan" >&2
    failed=$((failed + 1))
  fi
done
echo "segmented in $(( $(date +%s) - start )) s; $failed failure(s)"
"$bin/evaluate_segmentation" --gt-dir "$eval_dir" --pred-dir "$out" --json "$out/scores.json" \
  ${DENTAL_SEGMENTATION_POSITIONS_DIR:+--positions-dir "$DENTAL_SEGMENTATION_POSITIONS_DIR"}
