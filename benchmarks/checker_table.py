#!/usr/bin/env python3
"""The independent checker on every test plan's certificate (issue 22): default options,
--no-merge, and the static cover (--max-speed-ratio 0); per certificate the checker's verdict,
counts and time, then totals. Two checkers run at once (this machine has 2 cores).

Usage: benchmarks/checker_table.py build/guardspeed [--csv FILE]
"""
import concurrent.futures
import glob
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHECKER = os.path.join(ROOT, "checker", "guardspeed_check.py")
MODES = {"default": [], "no-merge": ["--no-merge"], "static cover": ["--max-speed-ratio", "0"]}


def one(cli, plan, mode, tmp):
    cert = os.path.join(tmp, "%s.%s.json" % (os.path.basename(plan), mode.replace(" ", "-")))
    subprocess.run([cli, "verify", plan, "-q", "--certificate", cert] + MODES[mode], check=False,
                   capture_output=True)
    t = time.monotonic()
    r = subprocess.run([sys.executable, CHECKER, cert, plan, "--quiet"], capture_output=True, text=True)
    seconds = time.monotonic() - t
    line = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr.strip()
    counts = [int(x) for x in re.findall(r"(\d+) (?:cells|mobile\)|leaves|guard sets|hull sides|spokes)", line)]
    os.unlink(cert)
    return plan, mode, line.split(":")[0], counts, seconds


def main():
    cli = sys.argv[1]
    plans = sorted(p for p in glob.glob(os.path.join(ROOT, "tests", "data", "polygons", "*", "*"))
                   if not p.endswith((".md", "LICENSE")))
    rows = []
    with tempfile.TemporaryDirectory() as tmp, concurrent.futures.ThreadPoolExecutor(2) as pool:
        jobs = [pool.submit(one, cli, p, m, tmp) for m in MODES for p in plans]
        for k, j in enumerate(jobs):
            rows.append(j.result())
            print("checked %d of %d" % (k + 1, len(jobs)), file=sys.stderr, end="\r")
    print(file=sys.stderr)
    print("| options | certificates | VERIFIED | cells (mobile) | leaves | guard sets | hull sides | spokes | "
          "checker s: total | median | max (plan) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for mode in MODES:
        mine = [r for r in rows if r[1] == mode]
        tot = [sum(r[3][i] for r in mine if len(r[3]) == 6) for i in range(6)]
        times = sorted(r[4] for r in mine)
        worst = max(mine, key=lambda r: r[4])
        print("| %s | %d | %d | %d (%d) | %d | %d | %d | %d | %.1f | %.2f | %.1f (%s) |" %
              (mode, len(mine), sum(r[2] == "VERIFIED" for r in mine), tot[0], tot[1], tot[2], tot[3], tot[4], tot[5],
               sum(times), times[len(times) // 2], worst[4], os.path.basename(worst[0])))
    bad = [r for r in rows if r[2] != "VERIFIED"]
    print()
    print("all %d certificates: %d VERIFIED, %d not (%s); checker time %.1f s in all" %
          (len(rows), len(rows) - len(bad), len(bad), ", ".join("%s %s: %s" % (os.path.basename(r[0]), r[1], r[2])
                                                             for r in bad) or "none", sum(r[4] for r in rows)))
    if "--csv" in sys.argv:
        with open(sys.argv[sys.argv.index("--csv") + 1], "w") as f:
            f.write("plan,options,verdict,cells,mobile,leaves,guard_sets,hull_sides,spokes,seconds\n")
            for r in rows:
                f.write("%s,%s,%s,%s,%.3f\n" % (os.path.basename(r[0]), r[1], r[2], ",".join(map(str, r[3])), r[4]))


if __name__ == "__main__":
    main()
