#!/usr/bin/env python3
"""Threads that pay (issue 24): the default `solve` (verified, merged, proved) of generated
star-shaped plans on one worker and on two, wall time and CPU time (user + sys of the process),
medians of alternating runs, with the plan compared: every run's summary report (guards, speed,
verdicts, counts) must be the same on either number of threads, or the benchmark fails.

The machine's load average is printed before and after, so that a reader sees how idle it was.

Usage: benchmarks/threads_table.py build/guardspeed [N ...] [--runs R]
(default N: 20000 100000; R: 3)
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def generate(cli, n, path):
    """`guardspeed generate star`: valid by construction at any size (seed 1)."""
    with open(path, "w") as out:
        subprocess.run([cli, "generate", "star", "--vertices", str(n), "--seed", "1"], stdout=out, check=True,
                       stderr=subprocess.DEVNULL)


def run(cli, plan, threads, report):
    """One solve; its wall time, CPU time and summary report (without the timings)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run([cli, "solve", plan, "-q", "--threads", str(threads), "--report", "summary", "--json", report],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in (0, 2):
        raise SystemExit("guardspeed exited %d on %s: %s" % (p.returncode, plan, p.stderr.strip()))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(report) as f:
        r = json.load(f)
    r.pop("timings_ms", None)
    return wall, cpu, r


def main():
    args = sys.argv[1:]
    if not args:
        raise SystemExit(__doc__)
    cli = args.pop(0)
    runs, sizes = 3, []
    while args:
        a = args.pop(0)
        if a == "--runs":
            runs = int(args.pop(0))
        else:
            sizes.append(int(a))
    sizes = sizes or [20000, 100000]
    print("load average before: %.2f %.2f %.2f (%d cores)" % (os.getloadavg() + (os.cpu_count(),)))
    print("| n | guards | threads 1 wall s | threads 2 wall s | speed-up | threads 1 CPU s | threads 2 CPU s | same plan |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            plan = os.path.join(tmp, "star-%d.wkt" % n)
            generate(cli, n, plan)
            walls, cpus, plans = {1: [], 2: []}, {1: [], 2: []}, set()
            for _ in range(runs):
                for t in (1, 2):
                    wall, cpu, r = run(cli, plan, t, os.path.join(tmp, "r.json"))
                    walls[t].append(wall)
                    cpus[t].append(cpu)
                    plans.add(json.dumps(r, sort_keys=True))
                    guards = r["guards_total"]
            same = len(plans) == 1
            w1, w2 = statistics.median(walls[1]), statistics.median(walls[2])
            print("| %d | %d | %.2f | %.2f | %.2fx | %.2f | %.2f | %s |" %
                  (n, guards, w1, w2, w1 / w2, statistics.median(cpus[1]), statistics.median(cpus[2]),
                   "yes" if same else "NO"))
            sys.stdout.flush()
            if not same:
                raise SystemExit("the plan differs between runs or thread counts at n = %d" % n)
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
