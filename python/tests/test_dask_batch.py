"""dental_segmentation.batch on a Dask LocalCluster of 2 worker processes: 10 generated jaws, one
worker killed during the run, all outputs identical to a sequential run; then the command line."""
import filecmp
import os
import shutil
import signal
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import pytest

import dental_segmentation as ds

distributed = pytest.importorskip("distributed")
from dental_segmentation import batch  # noqa: E402


@pytest.fixture(scope="module")
def work():
    d = os.path.join(os.environ.get("DS_TEST_DIR", "/tmp/dental_segmentation_python_tests"), "dask")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(os.path.join(d, "in", "upper"))
    os.makedirs(os.path.join(d, "in", "lower"))

    def make(i):
        jaw = "upper" if i % 2 else "lower"
        v, f, l, _ = ds.make_synthetic_jaw(faces=12000, jaw=jaw, seed=i, missing=[36] if i == 4 else [])
        ds.write_labeled_ply(os.path.join(d, "in", jaw, "jaw_%d.ply" % i), v, f, l)

    with ThreadPoolExecutor(2) as pool:  # the generator releases the GIL
        list(pool.map(make, range(10)))
    # the sequential run
    for source, base in batch.list_jobs([os.path.join(d, "in")], os.path.join(d, "sequential")):
        out = batch.outputs_of(os.path.join(d, "sequential"), base)
        os.makedirs(os.path.dirname(out["ply"]), exist_ok=True)
        ds.segment_file(source, ply=out["ply"], json=out["json"])
    return d


def same_outputs(a, b):
    names = []
    for d, _, files in os.walk(a):
        for f in files:
            if f.endswith((".ply", ".json")) and not f.endswith(".result.json") and not f.startswith("summary"):
                rel = os.path.relpath(os.path.join(d, f), a)
                names.append(rel)
                assert filecmp.cmp(os.path.join(a, rel), os.path.join(b, rel), shallow=False), rel
    return len(names)


def parts(d):
    return [os.path.join(r, f) for r, _, fs in os.walk(d) for f in fs if ".part" in f]


def test_a_killed_worker_changes_nothing(work):
    from distributed import Client
    out = os.path.join(work, "dask")
    # the batch's own cluster (its workers started with the batch's configuration)
    with batch.local_cluster(2) as cluster, Client(cluster) as client:
        def profiling():
            import dask
            return dask.config.get("distributed.worker.profile.enabled")
        assert list(client.run(profiling).values()) == [False, False]
        killed = []

        def on_result(row):
            if killed:
                return
            busy = [w for w, keys in client.processing().items() if keys] or list(client.processing())
            pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
            os.kill(pid, signal.SIGKILL)
            killed.append(busy[0])

        s = batch.run([os.path.join(work, "in")], out, client, on_result=on_result)
        assert killed, "no worker was killed"
        assert s["ok"] == 10 and s["failed"] == 0, s
        assert same_outputs(os.path.join(work, "sequential"), out) == 20
        assert not parts(out)
        client.wait_for_workers(2)
        assert list(client.run(profiling).values()) == [False, False]  # the restarted worker's too
        # run again: everything skipped
        again = batch.run([os.path.join(work, "in")], out, client)
        assert again["skipped"] == 10


def test_command_line(work):
    bad = os.path.join(work, "bad")
    os.makedirs(bad, exist_ok=True)
    open(os.path.join(bad, "empty.stl"), "w").close()
    shutil.copy(os.path.join(work, "in", "lower", "jaw_0.ply"), bad)
    out = os.path.join(work, "cli")
    r = subprocess.run([sys.executable, "-m", "dental_segmentation.batch", bad, out, "--workers", "2", "--quiet"])
    assert r.returncode == 6  # one scan failed
    with open(os.path.join(out, "summary.csv")) as f:
        rows = f.read().splitlines()
    assert rows[0] == "file,status,error,teeth,jaw,fdi,warnings,seconds"
    assert any(",failed," in x and "the file is empty" in x for x in rows)
    assert any(",ok,,14,lower," in x for x in rows)
    assert filecmp.cmp(os.path.join(out, "jaw_0.ply"), os.path.join(work, "sequential", "lower", "jaw_0.ply"),
                       shallow=False)
