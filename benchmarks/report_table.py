#!/usr/bin/env python3
"""Reports that scale (issue 24): the JSON report of generated star-shaped plans written streamed
(`--report full`, pieces and cells one at a time) and compact (`--report cells`, `--report summary`),
against the same run writing no report: wall time, peak memory (the process's maximum resident
set) and the report's size, medians of alternating runs.

Usage: benchmarks/report_table.py build/guardspeed [N ...] [--runs R] [--options "..."]
(default N: 20000 100000; options: --no-verify --no-merge, the planning alone)
"""
import math
import os
import random
import shlex
import statistics
import subprocess
import sys
import tempfile


def star(n, seed=24):
    """A star-shaped plan round the origin: n vertices at strictly increasing angles (gaps 0.5 to
    1.5 times the mean), radii 1e6 to 3e6, integer coordinates (the rounding keeps the order)."""
    rng = random.Random(seed)
    gaps = [rng.uniform(0.5, 1.5) for _ in range(n)]
    total = sum(gaps)
    a, out = 0.0, []
    for g in gaps:
        a += g / total * 2 * math.pi
        r = rng.uniform(1e6, 3e6)
        out.append("%d %d" % (round(r * math.cos(a)), round(r * math.sin(a))))
    return "POLYGON((" + ", ".join(out + out[:1]) + "))\n"


def measure(cli, plan, extra, out):
    """Each configuration in a child of its own (so that ru_maxrss is its own)."""
    code = ("import resource,subprocess,sys,time;t=time.monotonic();"
            "p=subprocess.run(sys.argv[1:],stdout=subprocess.DEVNULL,stderr=subprocess.DEVNULL);"
            "print(time.monotonic()-t,resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss,p.returncode)")
    r = subprocess.run([sys.executable, "-c", code, cli, "solve", plan, "-q"] + extra + out, capture_output=True,
                       text=True, check=True)
    wall, kib, rc = r.stdout.split()
    if rc not in ("0", "2"):
        raise SystemExit("guardspeed exited %s on %s" % (rc, plan))
    return float(wall), int(kib) / 1024


def main():
    args = sys.argv[1:]
    cli = args.pop(0)
    runs = 3
    options = ["--no-verify", "--no-merge"]
    sizes = []
    while args:
        a = args.pop(0)
        if a == "--runs":
            runs = int(args.pop(0))
        elif a == "--options":
            options = shlex.split(args.pop(0))
        else:
            sizes.append(int(a))
    sizes = sizes or [20000, 100000]
    print("| n | report | wall s | / no report | peak MiB | report MB |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            plan = os.path.join(tmp, "star-%d.wkt" % n)
            with open(plan, "w") as f:
                f.write(star(n))
            configs = [("none", []), ("full", ["--report", "full"]), ("cells", ["--report", "cells"]),
                       ("summary", ["--report", "summary"])]
            results = {name: [] for name, _ in configs}
            for _ in range(runs):
                for name, extra in configs:
                    out = [] if name == "none" else ["--json", os.path.join(tmp, "r.json")]
                    wall, peak = measure(cli, plan, options + extra, out)
                    size = os.path.getsize(os.path.join(tmp, "r.json")) / 1e6 if out else 0
                    results[name].append((wall, peak, size))
            base = statistics.median(w for w, _, _ in results["none"])
            for name, _ in configs:
                w = statistics.median(x[0] for x in results[name])
                m = statistics.median(x[1] for x in results[name])
                size = results[name][-1][2]
                print("| %d | %s | %.2f | %.2fx | %.0f | %s |" % (n, name, w, w / base, m,
                                                                  "-" if name == "none" else "%.1f" % size))
    print()
    print("options: %s; %d alternating runs, medians" % (" ".join(options), runs))


if __name__ == "__main__":
    main()
