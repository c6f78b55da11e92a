#!/usr/bin/env bash
# A Slurm job that runs dental_segmentation.batch on a Dask cluster of its nodes: the scheduler
# and the batch on the first node, one Dask worker per task elsewhere (no dask-jobqueue needed).
# The package (build/python) and the scans must be on a file system all nodes share.
#
#   sbatch --nodes 4 --ntasks-per-node 8 scripts/dask_slurm_workers.sh IN_DIR OUT_DIR
#
#SBATCH --job-name=dental_segmentation
#SBATCH --cpus-per-task=1
set -euo pipefail
IN=${1:?usage: dask_slurm_workers.sh IN_DIR OUT_DIR}
OUT=${2:?usage: dask_slurm_workers.sh IN_DIR OUT_DIR}
export PYTHONPATH=${DENTAL_SEGMENTATION_PYTHONPATH:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/python}${PYTHONPATH:+:$PYTHONPATH}
scheduler_file=$OUT/.dask-scheduler-$SLURM_JOB_ID.json
mkdir -p "$OUT"
# the scheduler on this (the first) node
dask scheduler --scheduler-file "$scheduler_file" &
scheduler=$!
while [ ! -s "$scheduler_file" ]; do sleep 1; done
address=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['address'])" "$scheduler_file")
# one single-threaded worker per Slurm task, on every node of the job
srun --kill-on-bad-exit=0 dask worker "$address" --nthreads 1 --nworkers 1 --memory-limit 0 &
workers=$!
python3 -c "
import sys, time
from distributed import Client
c = Client(sys.argv[1]); n = int(sys.argv[2])
while len(c.scheduler_info()['workers']) < n: time.sleep(1)
" "$address" "$SLURM_NTASKS"
set +e
python3 -m dental_segmentation.batch "$IN" "$OUT" --scheduler "$address"
rc=$?
kill $workers $scheduler 2> /dev/null
rm -f "$scheduler_file"
exit $rc
