#!/usr/bin/env python3
"""Threads that pay and memory (issue 24): the default `solve` (verified, merged, proved) of
generated star-shaped plans on one worker and on two, wall time and CPU time (user + sys of the
process), medians of alternating runs, the largest peak resident memory, with the plan compared: every run's summary report (guards, speed,
verdicts, counts) must be the same on either number of threads, or the benchmark fails.

The machine's load average is printed before and after, so that a reader sees how idle it was.

Usage: benchmarks/threads_table.py build/guardspeed [N ...] [--runs R]
(default N: 20000 100000; R: 3)
"""
import json
import os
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
    """One solve in a child of its own (so that its peak resident memory is its own): wall time,
    CPU time (user + sys), peak MiB and the summary report (without the timings)."""
    code = ("import resource,subprocess,sys,time;t=time.monotonic();"
            "p=subprocess.run(sys.argv[1:],stdout=subprocess.DEVNULL,stderr=subprocess.PIPE,text=True);"
            "u=resource.getrusage(resource.RUSAGE_CHILDREN);"
            "print(time.monotonic()-t,u.ru_utime+u.ru_stime,u.ru_maxrss,p.returncode);"
            "sys.stderr.write(p.stderr)")
    p = subprocess.run([sys.executable, "-c", code, cli, "solve", plan, "-q", "--threads", str(threads), "--report",
                        "summary", "--json", report], capture_output=True, text=True, check=True)
    wall, cpu, kib, rc = p.stdout.split()
    if rc not in ("0", "2"):
        raise SystemExit("guardspeed exited %s on %s: %s" % (rc, plan, p.stderr.strip()))
    with open(report) as f:
        r = json.load(f)
    r.pop("timings_ms", None)
    return float(wall), float(cpu), int(kib) / 1024.0, r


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
    print("| n | guards | threads 1 wall s | threads 2 wall s | speed-up | threads 1 CPU s | threads 2 CPU s "
          "| peak MiB | bytes per vertex | same plan |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            plan = os.path.join(tmp, "star-%d.wkt" % n)
            generate(cli, n, plan)
            walls, cpus, plans, peak = {1: [], 2: []}, {1: [], 2: []}, set(), 0.0
            for _ in range(runs):
                for t in (1, 2):
                    wall, cpu, mib, r = run(cli, plan, t, os.path.join(tmp, "r.json"))
                    walls[t].append(wall)
                    cpus[t].append(cpu)
                    peak = max(peak, mib)
                    plans.add(json.dumps(r, sort_keys=True))
                    guards = r["guards_total"]
            same = len(plans) == 1
            w1, w2 = statistics.median(walls[1]), statistics.median(walls[2])
            print("| %d | %d | %.2f | %.2f | %.2fx | %.2f | %.2f | %.0f | %.0f | %s |" %
                  (n, guards, w1, w2, w1 / w2, statistics.median(cpus[1]), statistics.median(cpus[2]), peak,
                   peak * 1048576 / n, "yes" if same else "NO"))
            sys.stdout.flush()
            if not same:
                raise SystemExit("the plan differs between runs or thread counts at n = %d" % n)
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
