#!/usr/bin/env bash
# segment_teeth's batch mode on 12 generated jaws, one corrupt and one empty file, 2 at a time:
# outputs identical to single runs, 2 error rows, rc 6; killed (SIGTERM, then SIGKILL) after 5
# scans and run again: the rest is done, nothing done before is redone, no file is half written.
#
#   batch_mode.sh SEGMENT_TEETH MAKE_SYNTHETIC_JAW WORK_DIR
set -euo pipefail
SEG=$1
MAKE=$2
W=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$W"
mkdir -p "$W/in/lower" "$W/in/upper" "$W/single/lower" "$W/single/upper"

# 12 jaws: upper and lower, some with missing teeth, crowding or in plaster; generated 2 at a time
jaws=()
for i in $(seq 1 12); do
  if (( i % 2 )); then jaws+=("lower/jaw_$i"); else jaws+=("upper/jaw_$i"); fi
done
for i in $(seq 1 12); do
  if (( i % 2 )); then jaw=lower; else jaw=upper; fi
  extra=""
  case $i in
    3) extra="--missing 36" ;;
    4) extra="--missing 12,25" ;;
    5) extra="--crowding 1" ;;
    6) extra="--style plaster" ;;
    9) extra="--noise 0.03" ;;
  esac
  echo "$MAKE -o $W/in/$jaw/jaw_$i.ply --faces 20000 --jaw $jaw --seed $i $extra"
done | xargs -P 2 -I{} sh -c '{} > /dev/null'
: > "$W/in/empty.stl"
head -c 3000 "$W/in/lower/jaw_1.ply" > "$W/in/corrupt.ply"

# each jaw on its own
for j in "${jaws[@]}"; do
  "$SEG" "$W/in/$j.ply" -o "$W/single/$j.ply" --json "$W/single/$j.json" --quiet
done
same_as_single() { # OUT_DIR: every jaw's outputs there, identical to its single run
  for j in "${jaws[@]}"; do
    cmp -s "$1/$j.ply" "$W/single/$j.ply" || fail "$1/$j.ply differs from the single run's"
    cmp -s "$1/$j.json" "$W/single/$j.json" || fail "$1/$j.json differs from the single run's"
    [ -s "$1/$j.result.json" ] || fail "$1/$j.result.json is missing"
  done
}
count() { grep -c "$2" "$1" || true; }

# 1. the whole batch
set +e
"$SEG" "$W/in" -o "$W/out" -j 2 > "$W/out.log" 2>&1
rc=$?
set -e
cat "$W/out.log"
[ $rc -eq 6 ] || fail "rc $rc, expected 6 (some scans failed)"
[ "$(wc -l < "$W/out/summary.csv")" -eq 15 ] || fail "summary.csv should have a header and 14 rows"
[ "$(count "$W/out/summary.csv" ',ok,')" -eq 12 ] || fail "12 ok rows expected"
[ "$(count "$W/out/summary.csv" ',failed,')" -eq 2 ] || fail "2 failed rows expected"
grep -q 'empty.stl,failed,.*the file is empty' "$W/out/summary.csv" || fail "the empty file's row"
grep -q 'corrupt.ply,failed,.*truncated or corrupt' "$W/out/summary.csv" || fail "the corrupt file's row"
grep -q '"failed": 2' "$W/out/summary.json" || fail "summary.json counts"
grep -q $'\r' "$W/out.log" && fail "a progress line when not on a terminal"
same_as_single "$W/out"
# run again: everything skipped; --force: segmented again (new files)
inode=$(stat -c %i "$W/out/lower/jaw_1.ply")
"$SEG" "$W/in" -o "$W/out" -j 2 --quiet && fail "rc 0 with two bad files"
[ "$(count "$W/out/summary.csv" ',skipped,')" -eq 12 ] || fail "a second run should skip the 12 done"
[ "$(stat -c %i "$W/out/lower/jaw_1.ply")" = "$inode" ] || fail "a skipped scan was written again"
"$SEG" "$W/in/lower" -o "$W/out/lower" --force --quiet
[ "$(stat -c %i "$W/out/lower/jaw_1.ply")" != "$inode" ] || fail "--force did not segment again"
same_as_single "$W/out"

# 2. killed after 5 scans, then run again
for sig in TERM KILL; do
  out="$W/out_$sig"
  "$SEG" "$W/in" -o "$out" -j 2 --quiet &
  pid=$!
  for k in $(seq 1 6000); do
    n=$( (find "$out" -name "*.result.json" 2> /dev/null || true) | wc -l)
    [ "$n" -ge 5 ] && break
    sleep 0.02
  done
  kill -$sig $pid
  wait $pid || true
  # no scan's process outlives the batch
  for k in $(seq 1 100); do pgrep -f -- "-o $out" > /dev/null || break; sleep 0.05; done
  pgrep -f -- "-o $out" > /dev/null && fail "SIG$sig: a scan's process outlived the batch"
  done_before=$(find "$out" -name '*.result.json' | sort)
  n=$(echo "$done_before" | wc -l)
  echo "SIG$sig after $n scans"
  [ "$n" -ge 5 ] && [ "$n" -lt 12 ] || fail "SIG$sig: $n scans done when killed (expected 5 to 11)"
  # whatever has an output's name is whole
  for f in $(find "$out" -name '*.ply'); do
    cmp -s "$f" "$W/single/${f#$out/}" || fail "SIG$sig: $f is not the whole output"
  done
  if [ $sig = TERM ]; then
    [ "$(count "$out/summary.csv" ',interrupted,')" -ge 1 ] || fail "SIGTERM: no interrupted row in the summary"
    [ -z "$(find "$out" -name '*.part*')" ] || fail "SIGTERM: .part files left"
  fi
  inodes=$(for f in $done_before; do stat -c %i "$f" "${f%.result.json}.ply"; done)
  set +e
  "$SEG" "$W/in" -o "$out" -j 2 --quiet
  rc=$?
  set -e
  [ $rc -eq 6 ] || fail "SIG$sig: rc $rc of the second run, expected 6"
  [ -z "$(find "$out" -name '*.part*')" ] || fail "SIG$sig: .part files left after the second run"
  same_as_single "$out"
  [ "$(for f in $done_before; do stat -c %i "$f" "${f%.result.json}.ply"; done)" = "$inodes" ] ||
    fail "SIG$sig: a scan done before the kill was segmented again"
  [ "$(count "$out/summary.csv" ',skipped,')" -eq "$n" ] || fail "SIG$sig: $n skipped rows expected"
  [ "$(count "$out/summary.csv" ',ok,')" -eq $((12 - n)) ] || fail "SIG$sig: $((12 - n)) ok rows expected"
done

# 3. the tooth meshes, one folder per scan
"$SEG" "$W/in/lower/jaw_1.ply" "$W/in/lower/jaw_3.ply" -o "$W/out_teeth" --teeth --quiet
[ "$(ls "$W/out_teeth/jaw_1_teeth" | grep -c '^tooth_.*\.ply$')" -eq 14 ] || fail "--teeth: 14 tooth meshes expected for jaw_1"
[ "$(ls "$W/out_teeth/jaw_3_teeth" | grep -c '^tooth_.*\.ply$')" -eq 13 ] || fail "--teeth: 13 tooth meshes expected for jaw_3 (36 missing)"
[ -z "$(find "$W/out_teeth" -name '*.part*')" ] || fail "--teeth: .part left"

# 4. bad command lines
"$SEG" "$W/in" > /dev/null 2>&1 && fail "batch without -o"
"$SEG" "$W/in" -o "$W/x" --seeds s.json > /dev/null 2>&1 && fail "batch with --seeds"
"$SEG" "$W/in/lower/jaw_1.ply" -o "$W/x.ply" --teeth > /dev/null 2>&1 && fail "--teeth for one scan"
# 5. the output folder is the input folder: no scan is replaced by its labelled copy
cp "$W/in/lower/jaw_1.ply" "$W/jaw_1_before.ply"
set +e
"$SEG" "$W/in/lower" -o "$W/in/lower" --quiet
rc=$?
set -e
[ $rc -eq 6 ] || fail "-o the input folder: rc $rc, expected 6"
cmp -s "$W/in/lower/jaw_1.ply" "$W/jaw_1_before.ply" || fail "-o the input folder: a scan was replaced"
grep -q 'would replace it' "$W/in/lower/summary.csv" || fail "-o the input folder: no error row"
echo "batch mode: all checks passed"
