#!/usr/bin/env python3
"""Plans at scale (issue 26): (1) the shared simple test plans through `guardspeed batch -j 2` and
through guardspeed.dask on a 2-worker LocalCluster, alternately, same reports; (2) `batch
--files-from` over N generated plans, killed with SIGKILL (the whole process group) half way,
then `--resume`: every plan once in summary.csv, every report whole, no temporary file left.

Usage: PYTHONPATH=build/python benchmarks/batch_table.py build/guardspeed [N=2000] [--runs 2]
"""
import csv
import glob
import json
import math
import os
import random
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def simple_test_plans():
    data = os.path.join(ROOT, "tests", "data", "polygons")
    return sorted(p for p in glob.glob(os.path.join(data, "*", "*"))
                  if not p.endswith((".md", "LICENSE")) and "with_holes" not in p)


def star_plan(rng, k):
    """A star-shaped plan round the origin: strictly increasing angles (gaps between 0.05 and 2
    radians), radii 300..1000, integer vertices (the rounding keeps the angular order)."""
    while True:
        gaps = [rng.uniform(0.05, 1.0) for _ in range(k)]
        total = sum(gaps)
        if max(gaps) / total * 2 * math.pi < 2.0:
            break
    pts, a = [], rng.uniform(0, 2 * math.pi)
    for g in gaps:
        a += g / total * 2 * math.pi
        r = rng.uniform(300, 1000)
        pts.append((round(r * math.cos(a)), round(r * math.sin(a))))
    return "POLYGON((" + ", ".join("%d %d" % p for p in pts + pts[:1]) + "))\n"


def dask_vs_batch(cli, runs):
    import distributed
    import guardspeed.dask
    plans = simple_test_plans()
    batch_s, dask_s = [], []
    with tempfile.TemporaryDirectory() as tmp:
        t = time.monotonic()
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
        client = distributed.Client(cluster)
        start_s = time.monotonic() - t
        for run in range(runs):
            out = os.path.join(tmp, "batch%d" % run)
            t = time.monotonic()
            subprocess.run([cli, "batch", *plans, "--out", out, "-j", "2", "-q"], check=False,
                           stderr=subprocess.DEVNULL)
            batch_s.append(time.monotonic() - t)
            t = time.monotonic()
            rows = guardspeed.dask.solve_many(plans, client, out=os.path.join(tmp, "dask%d" % run))
            dask_s.append(time.monotonic() - t)
        same = 0
        for row in csv.DictReader(open(os.path.join(tmp, "batch0", "summary.csv"))):
            mine = next(r for r in rows if r["file"] == row["file"])
            theirs = json.load(open(row["report"]))
            theirs.pop("timings_ms")
            report = dict(mine["report"])
            report.pop("timings_ms")
            same += report == theirs
        client.close()
        cluster.close()
    print("## Dask against batch: %d shared simple test plans, 2 workers x 1 thread, %d alternating runs" %
          (len(plans), runs))
    print()
    print("| | wall s (median) | runs |")
    print("|---|---|---|")
    print("| `guardspeed batch -j 2` | %.2f | %s |" % (statistics.median(batch_s), ", ".join("%.2f" % s for s in batch_s)))
    print("| `guardspeed.dask.solve_many` (LocalCluster, 2 workers) | %.2f | %s |" %
          (statistics.median(dask_s), ", ".join("%.2f" % s for s in dask_s)))
    print()
    print("Dask / batch: %.2fx (goal: within 1.3x); cluster start-up %.2f s (not counted); reports equal: %d of %d" %
          (statistics.median(dask_s) / statistics.median(batch_s), start_s, same, len(plans)))
    print()


def kill_and_resume(cli, n):
    rng = random.Random(26)
    with tempfile.TemporaryDirectory() as tmp:
        plans = []
        os.makedirs(os.path.join(tmp, "plans"))
        for i in range(n):
            p = os.path.join(tmp, "plans", "star-%05d.wkt" % i)
            with open(p, "w") as f:
                f.write(star_plan(rng, rng.randint(8, 24)))
            plans.append(p)
        listing = os.path.join(tmp, "list.txt")
        with open(listing, "w") as f:
            f.write("# %d generated star-shaped plans\n" % n + "\n".join(plans) + "\n")
        out = os.path.join(tmp, "out")
        args = [cli, "batch", "--files-from", listing, "--out", out, "-j", "2", "-q"]
        t = time.monotonic()
        proc = subprocess.Popen(args, start_new_session=True, stderr=subprocess.DEVNULL)
        while True:
            done = len(glob.glob(os.path.join(out, "*.json"))) if os.path.isdir(out) else 0
            if done >= n // 2 or proc.poll() is not None:
                break
            time.sleep(0.01)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        killed_at = time.monotonic() - t
        reports = glob.glob(os.path.join(out, "*.json"))
        whole = 0
        for r in reports:
            try:
                whole += json.load(open(r))["schema"] == "guardspeed-report/1"
            except (ValueError, KeyError):
                pass
        leftovers_after_kill = [f for f in os.listdir(out) if f.startswith(".")]
        summary_after_kill = os.path.exists(os.path.join(out, "summary.csv"))
        t = time.monotonic()
        resumed = subprocess.run(args[:-1] + ["--resume"], capture_output=True, text=True)
        resume_s = time.monotonic() - t
        rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"))))
        files = [r["file"] for r in rows]
        reports_after = glob.glob(os.path.join(out, "*.json"))
        whole_after = sum(json.load(open(r))["schema"] == "guardspeed-report/1" for r in reports_after)
        leftovers = [f for f in os.listdir(out) if f.startswith(".")]
        codes = {}
        for r in rows:
            codes[r["exit_code"]] = codes.get(r["exit_code"], 0) + 1
        resume_line = next((l for l in resumed.stderr.splitlines() if "resuming" in l), "")
    print("## batch --files-from over %d generated plans, SIGKILL to the process group half way, then --resume" % n)
    print()
    print("| | |")
    print("|---|---|")
    print("| killed after | %.1f s, %d reports on disk, %d of them whole JSON reports |" % (killed_at, len(reports), whole))
    print("| left by the kill | %d hidden files (%s); summary.csv %s |" %
          (len(leftovers_after_kill), ", ".join(sorted({f.split('.')[-1] for f in leftovers_after_kill})) or "-",
           "present" if summary_after_kill else "absent"))
    print("| `--resume` | %.1f s; %s |" % (resume_s, resume_line.replace("guardspeed batch: ", "")))
    print("| summary.csv | %d rows, %d distinct plans, every plan once: %s; exit codes %s |" %
          (len(rows), len(set(files)), sorted(files) == sorted(plans), codes))
    print("| reports | %d, all whole: %s |" % (len(reports_after), whole_after == len(reports_after)))
    print("| hidden files left | %d |" % len(leftovers))
    print()


def main():
    cli = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 and not sys.argv[2].startswith("--") else 2000
    runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 2
    dask_vs_batch(cli, runs)
    kill_and_resume(cli, n)


if __name__ == "__main__":
    main()
