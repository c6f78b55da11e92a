"""Segment whole folders of scans on a Dask cluster (Debian: python3-distributed).

    python3 -m dental_segmentation.batch IN [IN ...] OUT [--scheduler ADDRESS] [--workers N]
                                         [--force] [--quiet]

With no --scheduler, a LocalCluster of N worker processes (default: the machine's cores) is
started on this machine; with one (tcp://host:8786) the scans are submitted to a running cluster
whose workers see the same files (a shared file system) and have this package on their
PYTHONPATH. Inputs may also be fsspec URLs (s3://..., http://...): each is read through fsspec
into a local temporary file on the worker; the outputs go to a local or shared folder.

What is written is what `segment_teeth DIR -o OUT -j N` writes, so that either may resume the
other: per scan OUT/PATH/NAME.ply (labelled), NAME.json (Teeth3DS) and NAME.result.json, each
written to a .part file of its own and renamed; a scan whose three outputs exist is skipped (--force redoes
it); OUT/summary.csv and summary.json. One task per scan; a scan that fails is an error row; a
worker that dies has its scans run again elsewhere (the scheduler's allowed failures, then
--retries more). On a terminal, Dask's progress bar; the dashboard's address is printed.
"""
import argparse
import csv
import io
import json
import os
import shutil
import sys
import tempfile
import time
import uuid

EXTENSIONS = (".ply", ".stl", ".obj", ".off")


def _is_url(path):
    return "://" in str(path) and not str(path).startswith("file://")


def list_jobs(inputs, out_dir):
    """(input, relative output base) per scan: files as given, folders searched recursively
    (sorted by relative path, the output folder skipped), fsspec URLs of files or folders."""
    jobs = []
    out_real = os.path.realpath(out_dir)
    for path in inputs:
        if _is_url(path):
            import fsspec
            fs, root = fsspec.core.url_to_fs(path)
            protocol = path.split("://", 1)[0]
            if fs.isdir(root):
                files = sorted(f for f in fs.find(root) if f.lower().endswith(EXTENSIONS))
                for f in files:
                    rel = os.path.relpath(f, root)
                    jobs.append((protocol + "://" + f, os.path.splitext(rel)[0]))
            else:
                jobs.append((path, os.path.splitext(os.path.basename(root))[0]))
        elif os.path.isdir(path):
            found = []
            for d, subdirs, files in os.walk(path):
                subdirs[:] = sorted(s for s in subdirs
                                    if os.path.realpath(os.path.join(d, s)) != out_real)
                for f in files:
                    if f.lower().endswith(EXTENSIONS):
                        found.append(os.path.relpath(os.path.join(d, f), path))
            for rel in sorted(found, key=lambda r: r.replace(os.sep, "/")):
                jobs.append((os.path.join(path, rel), os.path.splitext(rel)[0]))
        else:
            jobs.append((path, os.path.splitext(os.path.basename(path))[0]))
    return jobs


def outputs_of(out_dir, base):
    b = os.path.join(out_dir, base)
    return {"ply": b + ".ply", "json": b + ".json", "record": b + ".result.json"}


def _write_whole(path, text):
    """`text` as the file `path`, whole or not at all: a .part file of its own, then renamed."""
    fd, part = tempfile.mkstemp(prefix=os.path.basename(path) + ".part.", dir=os.path.dirname(path) or ".")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(part, path)
    except BaseException:
        if os.path.exists(part):
            os.remove(part)
        raise


def _remove_parts(path):
    """The NAME.part* files of an output (left by a run that was stopped)."""
    d, name = os.path.split(path)
    try:
        names = os.listdir(d or ".")
    except OSError:
        return
    for f in names:
        if f.startswith(name + ".part"):
            try:
                os.remove(os.path.join(d, f))
            except OSError:
                pass


def _row(file, status, result):
    row = {"file": file, "status": status, "code": 0, "error": "", "faces": 0, "teeth": 0, "jaw": "",
           "fdi": [], "warnings": [], "seconds": 0.0}
    row.update(result)
    row["status"] = status
    return row


_MALLOC_TUNED = False


def _tune_malloc():
    """Keeps glibc's malloc from returning freed memory to the system after every scan: a Dask
    worker's nanny sets MALLOC_TRIM_THRESHOLD_=65536 and runs tasks in a thread (an mmap'd arena),
    so that each scan's large arrays are unmapped when freed and faulted in again by the next (on
    the 62 real scans, 800k page faults and scans 1.4 times as slow as in a plain process, two
    workers on 2 cores). Thresholds of 256 MiB: the memory is reused instead."""
    global _MALLOC_TUNED
    if _MALLOC_TUNED:
        return
    _MALLOC_TUNED = True
    try:
        import ctypes
        libc = ctypes.CDLL("libc.so.6")
        M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
        libc.mallopt(M_TRIM_THRESHOLD, 256 << 20)
        libc.mallopt(M_MMAP_THRESHOLD, 256 << 20)
    except (OSError, AttributeError):
        pass  # not glibc


def segment_one(source, base, out_dir, force=False, threads=1, run=None):
    """One scan, on a worker: its outputs written whole, or skipped when they all exist. Returns
    the summary's row for it. `run`, the run's id, goes into the record: a task run again in the
    same run (its worker died after it wrote its outputs, before its result reached the client)
    finds its own record and reports it "ok", not "skipped"."""
    import dental_segmentation as ds
    _tune_malloc()
    outputs = outputs_of(out_dir, base)
    if not force and all(os.path.exists(p) for p in outputs.values()):
        try:
            with open(outputs["record"]) as f:
                record = json.load(f)
            return _row(source, "ok" if run is not None and record.get("run") == run else "skipped", record)
        except (OSError, ValueError):
            pass  # an unreadable record: segmented again
    for p in outputs.values():
        _remove_parts(p)
    if os.path.exists(outputs["record"]):
        os.remove(outputs["record"])
    start = time.perf_counter()
    local, tmp = source, None
    try:
        os.makedirs(os.path.dirname(outputs["ply"]) or ".", exist_ok=True)
        if _is_url(source):
            import fsspec
            tmp = tempfile.mkdtemp(prefix="dental_segmentation_")
            local = os.path.join(tmp, os.path.basename(source.split("://", 1)[1]))
            with fsspec.open(source, "rb") as src, open(local, "wb") as dst:
                shutil.copyfileobj(src, dst)
        s = ds.segment_file(local, ply=outputs["ply"], json=outputs["json"], threads=threads)
        result = {"code": 0, "error": "", "faces": s.number_of_faces, "teeth": len(s.teeth), "jaw": s.jaw,
                  "fdi": [t.fdi for t in s.teeth], "warnings": list(s.warnings),
                  "seconds": time.perf_counter() - start}
        record = dict(result, file=source)
        if run is not None:
            record["run"] = run
        _write_whole(outputs["record"], json.dumps(record, indent=1) + "\n")
        return _row(source, "ok", result)
    except Exception as e:  # an error row, not a retry: retries are for workers that die
        message = str(e) if isinstance(e, (ds.Error, ValueError, OSError)) else "%s: %s: %s" % (source, type(e).__name__, e)
        return _row(source, "failed", {"code": 2, "error": message, "seconds": time.perf_counter() - start})
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


def write_summary(out_dir, rows, seconds, workers):
    counts = {k: sum(r["status"] == k for r in rows) for k in ("ok", "skipped", "failed", "interrupted")}
    summary = {"output_dir": out_dir, "jobs": workers, "scans": len(rows), **counts, "seconds": seconds,
               "rows": rows}
    _write_whole(os.path.join(out_dir, "summary.json"), json.dumps(summary, indent=1) + "\n")
    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow(["file", "status", "error", "teeth", "jaw", "fdi", "warnings", "seconds"])
    for r in rows:
        done = r["status"] in ("ok", "skipped")
        w.writerow([r["file"], r["status"], r["error"], r["teeth"] if done else "", r["jaw"],
                    " ".join(str(x) for x in r["fdi"]), "; ".join(r["warnings"]), "%.3f" % r["seconds"]])
    _write_whole(os.path.join(out_dir, "summary.csv"), text.getvalue())
    return summary


def run(inputs, out_dir, client, force=False, retries=2, progress=False, on_result=None):
    """Segments the scans of `inputs` (files, folders, fsspec URLs) into `out_dir` on the Dask
    `client`, one task per scan; writes the summary and returns it. `on_result(row)` is called in
    this process as each scan ends (in the order they end)."""
    from distributed import as_completed
    start = time.perf_counter()
    os.makedirs(out_dir, exist_ok=True)
    jobs = list_jobs(inputs, out_dir)
    # keys of this run's own: a second run on the same client must not get the first one's
    # results back (they are still on the cluster until the client lets them go)
    run_id = uuid.uuid4().hex[:12]
    rows = [None] * len(jobs)
    seen = {}
    futures = {}
    for i, (source, base) in enumerate(jobs):
        outputs = outputs_of(out_dir, base)
        if not _is_url(source) and os.path.realpath(outputs["ply"]) == os.path.realpath(source):
            rows[i] = _row(source, "failed", {"code": 2, "error": "%s: its labelled copy %s would replace it; choose "
                                              "another output folder" % (source, outputs["ply"])})
            continue
        clash = [seen[os.path.normpath(o)] for o in outputs.values() if os.path.normpath(o) in seen]
        if clash:
            rows[i] = _row(source, "failed", {"code": 2, "error": "%s: its outputs would be among those of %s; rename one "
                                              "of them" % (source, jobs[clash[0]][0])})
            continue
        for o in outputs.values():
            seen[os.path.normpath(o)] = i
        f = client.submit(segment_one, source, base, out_dir, force, run=run_id, pure=False, retries=retries,
                          key="segment-%s-%d-%s" % (run_id, i, base.replace(os.sep, "/")))
        futures[f] = i
    if progress and futures:
        from distributed import progress as dask_progress
        dask_progress(list(futures), notebook=False)
    for f in as_completed(list(futures)):
        i = futures[f]
        try:
            rows[i] = f.result()
        except Exception as e:  # the task failed more often than the retries allow
            rows[i] = _row(jobs[i][0], "failed", {"code": 2, "error": "%s: %s" % (jobs[i][0], e)})
        if on_result:
            on_result(rows[i])
    workers = len(client.scheduler_info().get("workers", {}))
    return write_summary(out_dir, rows, time.perf_counter() - start, workers)


def local_cluster(workers, dashboard_address=None):
    """A LocalCluster for a batch of scans on this machine: one single-threaded worker process per
    core, without the workers' statistical profiler (it samples every thread's stack every 10 ms;
    on the 62 real scans, 2 workers on 2 cores, the run takes 2 % less time without it). A cluster
    of one's own keeps its configuration."""
    from distributed import LocalCluster
    # given to each nanny, which gives it to every worker it starts, a restarted one too
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=dashboard_address,
                        config={"distributed.worker.profile.enabled": False})


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m dental_segmentation.batch",
                                description="Segment folders of dental scans on a Dask cluster.")
    p.add_argument("paths", nargs="+", metavar="IN ... OUT", help="scans or folders of scans (or fsspec URLs), then the output folder")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster on this machine)")
    p.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster worker processes (default: the cores)")
    p.add_argument("--force", action="store_true", help="segment again the scans whose outputs are complete")
    p.add_argument("--retries", type=int, default=2, help="extra attempts of a scan whose worker died")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary line")
    a = p.parse_args(argv)
    if len(a.paths) < 2:
        p.error("expected at least one input and the output folder")
    inputs, out_dir = a.paths[:-1], a.paths[-1]
    from distributed import Client
    if a.scheduler:
        client = Client(a.scheduler)
        cluster = None
    else:
        cluster = local_cluster(a.workers, dashboard_address=":0" if not a.quiet else None)
        client = Client(cluster)
    try:
        if not a.quiet:
            print("dental_segmentation.batch: %d worker(s), dashboard %s" %
                  (len(client.scheduler_info()["workers"]), client.dashboard_link), file=sys.stderr)
        s = run(inputs, out_dir, client, force=a.force, retries=a.retries,
                progress=not a.quiet and sys.stderr.isatty())
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    if not a.quiet:
        for r in s["rows"]:
            if r["status"] == "failed":
                print("dental_segmentation.batch: FAILED " + r["error"], file=sys.stderr)
        print("dental_segmentation.batch: %d scans: %d segmented, %d skipped (done before), %d failed, in %.1f s; "
              "summary in %s" % (s["scans"], s["ok"], s["skipped"], s["failed"], s["seconds"],
                                 os.path.join(out_dir, "summary.csv")), file=sys.stderr)
    return 6 if s["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
