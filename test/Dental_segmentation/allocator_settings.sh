#!/usr/bin/env bash
# segment_teeth's allocator settings (examples/Dental_segmentation/process_memory.h) change its
# speed, never its results: on a generated jaw the labelled PLY and the JSON are byte-identical
# with the settings it chooses, with glibc's defaults (DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR) and
# with a GLIBC_TUNABLES of the user's own (kept as it is); a bad file fails the same way in each.
#
#   allocator_settings.sh SEGMENT_TEETH MAKE_SYNTHETIC_JAW WORK_DIR
set -euo pipefail
SEG=$1
MAKE=$2
W=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$W"
mkdir -p "$W"
"$MAKE" -o "$W/jaw.ply" --faces 30000 --jaw upper --seed 5 > /dev/null
printf 'ply\nformat ascii 1.0\nelement vertex 3\n' > "$W/bad.ply"
run() { # NAME ENV...
  local name=$1
  shift
  env "$@" "$SEG" "$W/jaw.ply" -o "$W/$name.ply" --json "$W/$name.json" --quiet || fail "$name: rc $?"
  set +e
  env "$@" "$SEG" "$W/bad.ply" -o "$W/${name}_bad.ply" --quiet 2> "$W/${name}_bad.txt"
  echo $? > "$W/${name}_bad.rc"
  set -e
  [ ! -e "$W/${name}_bad.ply" ] || fail "$name: an output was written for a bad file"
}
run chosen -u GLIBC_TUNABLES -u DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR
run defaults -u GLIBC_TUNABLES DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR=1
run users -u DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR GLIBC_TUNABLES=glibc.malloc.hugetlb=0
for name in defaults users; do
  cmp -s "$W/chosen.ply" "$W/$name.ply" || fail "the labelled PLY differs with the $name allocator settings"
  cmp -s "$W/chosen.json" "$W/$name.json" || fail "the JSON differs with the $name allocator settings"
  cmp -s "$W/chosen_bad.txt" "$W/${name}_bad.txt" || fail "the bad file's message differs with the $name settings"
  cmp -s "$W/chosen_bad.rc" "$W/${name}_bad.rc" || fail "the bad file's exit code differs with the $name settings"
done
[ "$(cat "$W/chosen_bad.rc")" != 0 ] || fail "a bad file gave rc 0"
echo "the same labels, JSON and error ($(cat "$W/chosen_bad.txt")) with the three allocator settings"
