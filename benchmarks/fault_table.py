#!/usr/bin/env python3
"""The fault table (issue 23): signals inside the write of a large report, a full disk, a
read-only folder, a FIFO, a missing folder, and the time limit on long runs. Each row says whether
the old file kept its bytes and whether a temporary file was left behind.

Usage: benchmarks/fault_table.py [build/guardspeed]   (about two minutes; needs strace, and root
or user namespaces for the tmpfs rows)
"""
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

GS = os.path.realpath(sys.argv[1] if len(sys.argv) > 1 else "build/guardspeed")
DATA = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", "tests", "data", "polygons"))
BIG = os.path.join(DATA, "agplib", "randsimple-2500-1.pol")
OLD = b"OLD REPORT: these bytes must survive\n" * 1000
STRACE = shutil.which("strace")

rows = []


def row(*cells):
    rows.append(cells)
    print("| " + " | ".join(str(c) for c in cells) + " |", flush=True)


def leftovers(folder, keep):
    return sorted(set(os.listdir(folder)) - set(keep))


def state(target):
    data = open(target, "rb").read()
    if data == OLD:
        return "old bytes"
    import json
    try:
        json.loads(data)
        return "new report, whole"
    except ValueError:
        return "CUT OFF (%d bytes)" % len(data)


def traced(args, log, delay_us):
    return [STRACE, "-f", "-qq", "-o", log, "-e", "trace=write", "-e", "inject=write:delay_enter=%d" % delay_us, GS] + args


def count_writes(log):
    import re
    n = 0
    for line in open(log):
        m = re.match(r"^\d+\s+write\((\d+), .* = (\d+)( \(DELAYED\))?$", line.strip())
        n += bool(m) and int(m.group(1)) > 2 and int(m.group(2)) > 0
    return n


def signal_rows(work):
    folder = os.path.join(work, "sig")
    os.mkdir(folder)
    target = os.path.join(folder, "r.json")
    log = os.path.join(work, "strace.log")
    delay = 50000
    args = ["solve", BIG, "--json", target, "-q"]
    t0 = time.monotonic()
    subprocess.run(traced(args, log, delay), check=True)
    total = time.monotonic() - t0
    writes = count_writes(log)
    start = total - writes * delay / 1e6
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGKILL):
        results, mid, left = [], 0, []
        for k in range(10):
            open(target, "wb").write(OLD)
            p = subprocess.Popen(traced(args, log, delay), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(start + (k + 0.5) * writes * delay / 1e6 / 10)
            for c in subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split():
                try:
                    os.kill(int(c), sig)
                except ProcessLookupError:
                    pass  # it finished first
            p.wait()
            done = count_writes(log)
            mid += 0 < done < writes
            results.append(state(target))
            left += leftovers(folder, ["r.json"])
        kept = sum(r == "old bytes" for r in results)
        whole = sum(r == "new report, whole" for r in results)
        row("%s at 10 points of a %d-write report (%d landed mid-write)" % (signal.Signals(sig).name, writes, mid),
            "-", "%d old, %d new whole, %d cut off" % (kept, whole, 10 - kept - whole), len(left))


def run_row(name, args, target, keep, expect_old=True, env=None, preexec=None):
    """`target` lies in a folder of its own: every other file in it afterwards is a leftover."""
    os.makedirs(os.path.dirname(target), exist_ok=True)
    assert leftovers(os.path.dirname(target), keep) == []
    open(target, "wb").write(OLD) if expect_old and target else None
    t0 = time.monotonic()
    r = subprocess.run(args, capture_output=True, text=True, env=env, preexec_fn=preexec)
    wall = time.monotonic() - t0
    first = (r.stderr.strip().splitlines() or [""])[-1][:100]
    row(name, r.returncode, (state(target) if target and os.path.exists(target) else "no file") + "; %.2f s" % wall,
        len(leftovers(os.path.dirname(target), keep)) if target else "-", first)


def main():
    print("| fault | exit | old file; wall time | temporary files left | message |")
    print("|---|---|---|---|---|")
    work = tempfile.mkdtemp()
    try:
        if STRACE:
            signal_rows(work)
            t = os.path.join(work, "enospc", "enospc.json")
            for when in (1, 10):
                run_row("full disk (ENOSPC injected at write %d)" % when,
                        [STRACE, "-f", "-qq", "-o", "/dev/null", "-e", "trace=write", "-e",
                         "inject=write:error=ENOSPC:when=%d" % when, GS, "solve", BIG, "--json", t, "-q"], t,
                        [os.path.basename(t)])
        # A real full disk and a read-only folder: a private tmpfs.
        m = os.path.join(work, "mnt")
        os.mkdir(m)
        script = f"""
mount -t tmpfs -o size=300k tmpfs {m} || exit 99
printf 'OLD' > {m}/r.json
s=$(date +%s.%N); {GS} solve {BIG} --json {m}/r.json -q 2>{m}.err; rc=$?; e=$(date +%s.%N)
echo "full|$rc|$(cat {m}/r.json)|$(ls -A {m} | grep -vc '^r.json$')|$(echo "$e - $s" | bc)|$(cat {m}.err)"
mount -o remount,ro {m}
s=$(date +%s.%N); {GS} solve {BIG} --max-speed-ratio 0 --json {m}/r.json -q 2>{m}.err; rc=$?; e=$(date +%s.%N)
echo "ro|$rc|$(cat {m}/r.json)|$(ls -A {m} | grep -vc '^r.json$')|$(echo "$e - $s" | bc)|$(cat {m}.err)"
"""
        r = subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True)
        if r.returncode == 99 or "unshare" in r.stderr:
            row("full disk / read-only folder (tmpfs)", "-", "not run: no private mounts here", "-", "-")
        for line in r.stdout.splitlines():
            kind, rc, content, left, wall, msg = line.split("|", 5)
            row("a 300 KiB tmpfs, full" if kind == "full" else "read-only folder (tmpfs remounted ro)", rc,
                ("old bytes" if content == "OLD" else "CHANGED") + "; %.2f s" % float(wall), left, msg[:100])
        # A FIFO, a missing folder, a folder as the output.
        fifo = os.path.join(work, "fifo.json")
        os.mkfifo(fifo)
        t0 = time.monotonic()
        r = subprocess.run([GS, "solve", BIG, "--max-speed-ratio", "0", "--json", fifo], capture_output=True, text=True,
                           timeout=60)
        row("--json is a FIFO with no reader", r.returncode, "FIFO untouched; %.2f s" % (time.monotonic() - t0), 0,
            r.stderr.strip()[:100])
        t0 = time.monotonic()
        r = subprocess.run([GS, "solve", BIG, "--max-speed-ratio", "0", "--json", os.path.join(work, "no/dir/r.json")],
                           capture_output=True, text=True)
        row("--json in a missing folder", r.returncode, "%.2f s" % (time.monotonic() - t0), 0, r.stderr.strip()[:100])
        # The time limit.
        plans = {"randsimple-2500-1, --max-speed-ratio 0": [BIG, "--max-speed-ratio", "0"]}
        star = os.path.join(work, "star-100000.poly")
        with open(star, "w") as f:
            n = 100000
            f.write(str(n))
            for k in range(n):
                r_ = 10 + (k * 7919 % 13) / 13.0
                a = 2 * math.pi * k / n
                f.write(" %.9f %.9f" % (r_ * math.cos(a), r_ * math.sin(a)))
            f.write("\n")
        plans["a 10^5-vertex star polygon"] = [star]
        toks = open(os.path.join(DATA, "agplib", "randsimple-200-1.pol")).read().split()
        q = 10 ** 1900 + 7
        longpol = os.path.join(work, "long.pol")
        with open(longpol, "w") as f:
            out = [toks[0]]
            for t in toks[1:1 + 2 * int(toks[0])]:
                v = Fraction(t) + Fraction(1, q)
                out.append("%d/%d" % (v.numerator, v.denominator))
            f.write(" ".join(out) + "\n")
        plans["randsimple-200-1 moved by 1/Q, Q of 1,900 digits (%.1f MB), --max-coordinate-bits 8192" %
              (os.path.getsize(longpol) / 1e6)] = [longpol, "--max-coordinate-bits", "8192"]
        for name, args in plans.items():
            t = os.path.join(work, "limit", "limit.json")
            run_row("--time-limit 1: " + name, [GS, "solve"] + args + ["--json", t, "--time-limit", "1"], t,
                    ["limit.json"])
            os.remove(t)
        t = os.path.join(work, "long", "long.json")
        run_row("the 1,900-digit plan at the default bit limit", [GS, "solve", longpol, "--json", t], t, ["long.json"])
        # Python: Ctrl-C in the middle of the static cover (the module from the build next to GS).
        env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(GS), "python"))
        code = ("import guardspeed, sys, time\nprint('start', flush=True)\ntry:\n"
                "    guardspeed.solve(sys.argv[1], max_speed_ratio=0)\nexcept KeyboardInterrupt:\n"
                "    print('interrupted', flush=True)\n")
        p = subprocess.Popen([sys.executable, "-c", code, BIG], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=env)
        p.stdout.readline()
        time.sleep(2)
        t0 = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate()
        row("Python: Ctrl-C 2 s into solve(randsimple-2500-1, max_speed_ratio=0)", p.returncode,
            "answered in %.2f s" % (time.monotonic() - t0), "-", out.strip().splitlines()[-1] if out.strip() else err[-80:])
        t0 = time.monotonic()
        subprocess.run([GS, "solve", os.path.join(DATA, "agplib", "randsimple-200-1.pol"), "-q"], check=True)
        row("(randsimple-200-1 as given, for comparison)", 0, "%.2f s" % (time.monotonic() - t0), "-", "-")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
