"""Faults against the command line (run by ctest as python.faults): outputs are checked before any
work, written whole or not at all under signals, a full disk and read-only folders, and the time
limit stops a run without writing anything. Writes are slowed and failed with strace's fault
injection (Debian's strace), so a signal lands inside the write of the report."""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import pytest

CLI = os.environ["GUARDSPEED_CLI"]
DATA = os.environ["GUARDSPEED_DATA"]
OFFICE = os.environ["GUARDSPEED_OFFICE"]
BIG = os.path.join(DATA, "agplib", "randsimple-2500-1.pol")  # a 1.3 MB JSON report
OLD = b"OLD REPORT: these bytes must survive\n" * 100
STRACE = shutil.which("strace")


def run(args, **kw):
    return subprocess.run([CLI] + args, capture_output=True, text=True, **kw)


def only_files(folder):
    return sorted(os.listdir(folder))


def is_complete_report(path):
    with open(path, "rb") as f:
        data = f.read()
    if data == OLD:
        return False
    report = json.loads(data)  # a cut-off report fails here
    assert report["schema"] == "guardspeed-report/1" and report["guards_total"] > 0
    return True


# ---- checks before work ------------------------------------------------------------------------

@pytest.mark.parametrize("case", ["missing_folder", "folder", "fifo", "input", "path_file", "not_a_folder"])
def test_outputs_are_checked_before_any_work(case, tmp_path):
    out = tmp_path / "r.json"
    args = ["solve", BIG, "--progress", "--max-speed-ratio", "0"]
    if case == "missing_folder":
        args += ["--json", str(tmp_path / "no" / "such" / "r.json")]
        want = "folder '%s' does not exist" % (tmp_path / "no" / "such")
    elif case == "folder":
        args += ["--json", str(tmp_path)]
        want = "--json names a folder, not a file"
    elif case == "fifo":
        os.mkfifo(out)
        args += ["--json", str(out)]
        want = "--json names a FIFO, not a regular file"
    elif case == "input":
        copy = tmp_path / "plan.pol"
        shutil.copy(BIG, copy)
        args = ["solve", str(copy), "--progress", "--svg", str(copy)]
        want = "--svg would overwrite the floor plan being read"
    elif case == "path_file":
        walk = tmp_path / "walk.txt"
        walk.write_text("0 0\n1 1\n")
        args = ["simulate", OFFICE, "--progress", "--intruder", "path", "--path", str(walk), "--json", str(walk)]
        want = "--json would overwrite the --path file being read"
    else:
        (tmp_path / "file").write_text("x")
        args += ["--json", str(tmp_path / "file" / "r.json")]
        want = "is not a folder"
    r = run(args, timeout=60)
    assert r.returncode == 1
    lines = r.stderr.splitlines()
    # One line, and no stage was started: the progress callback printed nothing before it.
    assert len(lines) == 1 and want in lines[0], r.stderr
    assert r.stdout == ""


# ---- signals in the middle of the write ---------------------------------------------------------

def traced(args, log, delay_us):
    return [STRACE, "-f", "-qq", "-o", log, "-e", "trace=write", "-e", "inject=write:delay_enter=%d" % delay_us,
            CLI] + args


def report_writes(log):
    """Completed writes to the report's file (any descriptor but stdout and stderr), from strace's log."""
    n = 0
    with open(log) as f:
        for line in f:
            m = re.match(r"^\d+\s+write\((\d+), .* = (\d+)( \(DELAYED\))?$", line.strip())
            n += bool(m) and int(m.group(1)) > 2 and int(m.group(2)) > 0
    return n


@pytest.mark.skipif(STRACE is None, reason="needs strace (Debian strace) for fault injection")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT, signal.SIGKILL])
def test_a_signal_during_the_write_leaves_the_old_file(sig, tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    target = folder / "r.json"
    log = str(tmp_path / "strace.log")
    delay = 60000  # 60 ms per 64 KiB: about 21 writes, 1.3 s of writing
    # Where the write starts and ends under strace, from one whole run.
    start = time.monotonic()
    subprocess.run(traced(["solve", BIG, "--json", str(target), "-q"], log, delay), check=True, timeout=120)
    total = time.monotonic() - start
    writes = report_writes(log)
    assert writes >= 15 and is_complete_report(target)
    write_start = total - writes * delay / 1e6
    mid_write = 0
    for k in range(10):
        target.write_bytes(OLD)
        at = write_start + (k + 0.5) * writes * delay / 1e6 / 10
        p = subprocess.Popen(traced(["solve", BIG, "--json", str(target), "-q"], log, delay),
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(at)
        # The signal goes to guardspeed itself (strace's child), not to strace.
        child = [int(x) for x in subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True,
                                                 text=True).stdout.split()]
        for c in child:
            try:
                os.kill(c, sig)
            except ProcessLookupError:
                pass  # it finished first: the checks below hold all the same
        p.wait(timeout=120)
        done = report_writes(log)
        mid_write += 0 < done < writes
        assert only_files(folder) == ["r.json"], "a temporary file was left behind"
        if target.read_bytes() != OLD:
            assert is_complete_report(target)  # the signal came after the rename
    assert mid_write >= 3, "too few signals landed inside the write (%d of 10)" % mid_write


# ---- a full disk --------------------------------------------------------------------------------

@pytest.mark.skipif(STRACE is None, reason="needs strace (Debian strace) for fault injection")
@pytest.mark.parametrize("when", [1, 5, 20])
def test_a_full_disk_leaves_every_old_file(when, tmp_path):
    json_out, svg_out = tmp_path / "r.json", tmp_path / "r.svg"
    json_out.write_bytes(OLD)
    svg_out.write_bytes(OLD)
    # The SVG is written after the JSON: a full disk there leaves both old files (all or none).
    r = subprocess.run([STRACE, "-f", "-qq", "-o", "/dev/null", "-e", "trace=write", "-e",
                        "inject=write:error=ENOSPC:when=%d" % when, CLI, "solve", BIG, "--json", str(json_out),
                        "--svg", str(svg_out), "-q"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1
    assert "No space left on device; no output of this run was written, old files are unchanged" in r.stderr
    assert len(r.stderr.splitlines()) == 1
    assert json_out.read_bytes() == OLD and svg_out.read_bytes() == OLD
    assert only_files(tmp_path) == ["r.json", "r.svg"]


def test_a_file_size_limit_is_a_full_disk(tmp_path):
    out = tmp_path / "r.json"
    out.write_bytes(OLD)

    def limit():
        import resource
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write then fails with EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (200000, 200000))

    r = subprocess.run([CLI, "solve", BIG, "--json", str(out)], capture_output=True, text=True, preexec_fn=limit,
                       timeout=120)
    assert r.returncode == 1 and "File too large" in r.stderr, r.stderr
    assert out.read_bytes() == OLD and only_files(tmp_path) == ["r.json"]


def mount_tmpfs_and_run(script):
    """Runs `script` (sh) in a private mount namespace; None when this machine allows none."""
    if shutil.which("unshare") is None:
        return None
    r = subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True, timeout=120)
    if "unshare failed" in r.stderr or "Operation not permitted" in r.stderr or "permission denied" in r.stderr.lower():
        return None
    return r


def test_a_real_full_disk_and_a_read_only_folder(tmp_path):
    m = tmp_path / "mnt"
    m.mkdir()
    script = f"""
set -u
mount -t tmpfs -o size=300k tmpfs {m} || {{ echo 'unshare failed' >&2; exit 0; }}
printf 'OLD' > {m}/r.json
{CLI} solve {BIG} --json {m}/r.json -q; echo "full=$?"
cat {m}/r.json; echo; ls -a {m} | tr '\\n' ' '; echo
mount -o remount,ro {m}
{CLI} solve {BIG} --json {m}/s.json --progress; echo "ro=$?"
"""
    r = mount_tmpfs_and_run(script)
    if r is None or "unshare failed" in r.stderr:
        pytest.skip("no private mounts here (needs root or user namespaces)")
    assert "full=1" in r.stdout and "No space left on device" in r.stderr
    assert "\nOLD\n" in r.stdout and ". .. r.json " in r.stdout
    assert "ro=1" in r.stdout
    ro = [l for l in r.stderr.splitlines() if "s.json" in l]
    assert len(ro) == 1 and "Read-only file system" in ro[0]
    assert "triangulating" not in r.stderr  # refused before any work


# ---- the time limit -----------------------------------------------------------------------------

def test_the_time_limit_stops_the_cover_and_writes_nothing(tmp_path):
    out = tmp_path / "r.json"
    out.write_bytes(OLD)
    start = time.monotonic()
    r = run(["solve", BIG, "--max-speed-ratio", "0", "--json", str(out), "--svg", str(tmp_path / "r.svg"),
             "--time-limit", "1"], timeout=120)
    elapsed = time.monotonic() - start
    assert r.returncode == 4, r.stderr
    line = r.stderr.strip()
    assert line.startswith("guardspeed: error: time limit of 1 s reached while ") and "nothing was written" in line
    assert len(r.stderr.splitlines()) == 1 and r.stdout == ""
    assert out.read_bytes() == OLD and only_files(tmp_path) == ["r.json"]
    assert elapsed < 30  # the whole static cover takes several times longer (benchmarks/fault_table.py measures it)


def test_the_time_limit_is_checked(tmp_path):
    for bad in ["-1", "nan", "1e10"]:
        r = run(["solve", OFFICE, "--time-limit", bad])
        assert r.returncode == 1 and "time-limit" in r.stderr, (bad, r.stderr)
    r = run(["solve", OFFICE, "--time-limit", "600", "--json", str(tmp_path / "r.json")])
    assert r.returncode == 0 and is_complete_report(tmp_path / "r.json")


PY_ENV = dict(os.environ)


def test_python_time_limit_raises_timeout_error():
    code = ("import guardspeed, sys\n"
            "try:\n"
            "    guardspeed.solve(sys.argv[1], max_speed_ratio=0, time_limit=0.5)\n"
            "except TimeoutError as e:\n"
            "    print('timeout:', e)\n")
    r = subprocess.run([sys.executable, "-c", code, BIG], capture_output=True, text=True, env=PY_ENV, timeout=120)
    assert r.returncode == 0 and r.stdout.startswith("timeout: time limit of 0.5 s reached while "), r.stdout + r.stderr


def test_python_ctrl_c_stops_a_solve():
    code = ("import guardspeed, sys, time\n"
            "print('start', flush=True)\n"
            "try:\n"
            "    guardspeed.solve(sys.argv[1], max_speed_ratio=0)\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True)\n")
    p = subprocess.Popen([sys.executable, "-c", code, BIG], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=PY_ENV)
    assert p.stdout.readline().strip() == "start"
    time.sleep(1.5)  # inside the static cover
    p.send_signal(signal.SIGINT)
    # On a loaded machine a run has been seen to finish as if no signal came (CI, with the
    # checker's test beside it): until the process ends, Ctrl-C is pressed again every 3 s (more
    # than the 2 s a handled one waits for the solve to stop before the caller gets its exception).
    for _ in range(10):
        try:
            p.wait(timeout=3)
            break
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert "interrupted" in out, "exit %s: %s" % (p.returncode, err)
    # (how fast: benchmarks/fault_table.py; the solve runs on a worker thread the caller abandons)
