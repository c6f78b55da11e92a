"""The Dask batch against a sequential run in one process, on a folder of scans:

    PYTHONPATH=build/python python3 benchmark/Dental_segmentation/benchmark_dask.py SCANS_DIR [WORKERS [REPEAT]]

prints the scans per second of each (median of REPEAT runs, interleaved), with and without the
cluster's start, and their ratio. Each scan's parallel stages run on one thread in both."""
import os
import shutil
import statistics
import sys
import tempfile
import time

from distributed import Client

from dental_segmentation import batch


def main():
    scans = sys.argv[1]
    workers = int(sys.argv[2]) if len(sys.argv) > 2 else os.cpu_count()
    repeat = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    tmp = tempfile.mkdtemp()
    jobs = batch.list_jobs([scans], tmp)
    seq, dask, dask_start = [], [], []
    try:
        for _ in range(repeat):
            out = os.path.join(tmp, "sequential")
            shutil.rmtree(out, ignore_errors=True)
            t = time.perf_counter()
            rows = [batch.segment_one(source, base, out) for source, base in jobs]
            seq.append(time.perf_counter() - t)
            ok = sum(r["status"] == "ok" for r in rows)
            out = os.path.join(tmp, "dask")
            shutil.rmtree(out, ignore_errors=True)
            t0 = time.perf_counter()
            with batch.local_cluster(workers) as cluster, Client(cluster) as client:
                client.wait_for_workers(workers)
                t1 = time.perf_counter()
                s = batch.run([scans], out, client)
                t2 = time.perf_counter()
            dask.append(t2 - t1)
            dask_start.append(t2 - t0)
            assert s["ok"] == ok, (s["ok"], ok)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    n = len(jobs)
    m = {k: statistics.median(v) for k, v in {"seq": seq, "dask": dask, "start": dask_start}.items()}
    print("%d scans, %d ok; medians of %d runs" % (n, ok, repeat))
    print("sequential, one process:   %6.2f scans/s (%.1f s)" % (n / m["seq"], m["seq"]))
    print("Dask, %d workers:           %6.2f scans/s (%.1f s), %.2fx" % (workers, n / m["dask"], m["dask"], m["seq"] / m["dask"]))
    print("Dask with the cluster's start: %6.2f scans/s (%.1f s), %.2fx" % (n / m["start"], m["start"], m["seq"] / m["start"]))


if __name__ == "__main__":
    main()
