#!/usr/bin/env bash
# segment_teeth's batch mode on a folder of scans, 1 and N at a time (N = the cores), REPEAT runs
# each, interleaved: the scans per second of each (median, min, max), their ratio, and the share
# of a scan's time spent outside its own segmentation (process start, scheduling, the summary).
# "-j 1" runs a scan's parallel stages on all cores (TBB), "-j 1 t1" on one, as each of "-j N"
# does: their ratio is the batch's own scaling, that to "-j 1" what a user gains.
#
#   scripts/benchmark_batch.sh SCANS_DIR [BUILD_DIR] [REPEAT]
set -euo pipefail
DIR=${1:?usage: benchmark_batch.sh SCANS_DIR [BUILD_DIR] [REPEAT]}
BUILD=${2:-build}
REPEAT=${3:-3}
SEG=$BUILD/examples/Dental_segmentation/segment_teeth
N=$(nproc)
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for r in $(seq 1 "$REPEAT"); do
  for c in 1 1t1 "$N"; do
    j=${c%t1}
    threads=0
    [ "$c" = 1t1 ] && threads=1
    rm -rf "$OUT/j$c"
    "$SEG" "$DIR" -o "$OUT/j$c" -j "$j" --threads $threads --quiet || true
    python3 - "$OUT/j$c/summary.json" "$c" "$j" >> "$OUT/runs.txt" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rows = [r for r in s["rows"] if r["status"] == "ok"]
inside = sum(r["seconds"] for r in rows)
print(sys.argv[2], sys.argv[3], len(rows), s["seconds"], inside)
PY
  done
done
python3 - "$OUT/runs.txt" "$N" <<'PY'
import statistics, sys
runs = [l.split() for l in open(sys.argv[1])]
n = sys.argv[2]
rate = {}
for c, j, scans, wall, inside in runs:
    rate.setdefault(c, []).append((int(scans) / float(wall), 1 - float(inside) / (float(wall) * int(j))))
med = {c: statistics.median([x for x, _ in v]) for c, v in rate.items()}
for c in ["1t1", "1", n]:
    r = [x for x, _ in rate[c]]
    o = [y for _, y in rate[c]]
    name = "-j 1, 1 thread" if c == "1t1" else f"-j {c}"
    print(f"{name:>15}: {med[c]:6.2f} scans/s (min {min(r):.2f}, max {max(r):.2f}), "
          f"time outside the scans' own work {100 * statistics.median(o):4.1f} %")
print(f"-j {n} against -j 1 with one thread per scan: {med[n] / med['1t1']:.2f}x; against -j 1 with "
      f"{n} threads per scan: {med[n] / med['1']:.2f}x (medians of {len(rate['1'])} runs)")
PY
