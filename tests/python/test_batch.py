"""`guardspeed batch` over every test plan with -j 2: a row per plan, equal to solving it alone; a
plan that fails is a row, not a stop (run by ctest)."""
import csv
import glob
import json
import os
import subprocess
import tempfile

CLI = os.environ["GUARDSPEED_CLI"]
DATA = os.environ["GUARDSPEED_DATA"]


def test_batch_rows_equal_single_reports():
    plans = sorted(p for p in glob.glob(os.path.join(DATA, "*", "*")) if not p.endswith((".md", "LICENSE")))
    holed = os.path.normpath(os.path.join(DATA, "..", "nested_hole.wkt"))
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([CLI, "batch"] + plans + [holed, "--out", out, "-j", "2"], capture_output=True, text=True)
        assert run.returncode == 2, run.stderr  # the nested hole fails; the others are proved
        assert "done" in run.stderr
        rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"))))
        assert [r["file"] for r in rows] == plans + [holed]
        bad = rows[-1]
        assert bad["exit_code"] == "1" and "lies inside hole 1" in bad["error"] and bad["guards"] == ""
        for row in rows[:-1]:
            assert row["exit_code"] == "0", row
            alone = json.loads(subprocess.run([CLI, "solve", row["file"], "--json", "-"], capture_output=True,
                                              text=True, check=True).stdout)
            mine = json.load(open(row["report"]))
            for key in ("guards_total", "partition_guards_total", "speed_ratio", "cells", "pieces"):
                assert mine[key] == alone[key], (row["file"], key)
            assert int(row["guards"]) == alone["guards_total"]
            assert float(row["speed_ratio"]) == alone["speed_ratio"]
            assert int(row["n"]) == alone["input"]["n"]


def test_batch_options_are_checked_before_any_plan():
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([CLI, "batch", os.path.join(DATA, "agplib", "min-8-1.pol"), "--out", out,
                              "--evader-speed", "-1"], capture_output=True, text=True)
        assert run.returncode == 1 and "evader-speed" in run.stderr and not os.listdir(out)


def test_batch_time_limit_is_per_plan_and_a_row():
    slow = os.path.join(DATA, "agplib", "randsimple-2500-1.pol")
    quick = os.path.join(DATA, "agplib", "min-8-1.pol")
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([CLI, "batch", slow, quick, "--out", out, "--max-speed-ratio", "0", "--time-limit", "0.5"],
                             capture_output=True, text=True)
        assert run.returncode == 2, run.stderr
        rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"))))
        assert [r["exit_code"] for r in rows] == ["4", "0"]
        assert "time limit of 0.5 s reached while" in rows[0]["error"] and rows[0]["report"] == ""
        assert not os.path.exists(os.path.join(out, "randsimple-2500-1.json"))
        assert sorted(os.listdir(out)) == ["min-8-1.json", "summary.csv"]


def test_batch_in_chunks_files_from_and_resume(tmp_path):
    plans = sorted(glob.glob(os.path.join(DATA, "agplib", "min-*.pol")))[:5]
    assert len(plans) == 5
    out = tmp_path / "out"
    listing = tmp_path / "plans.txt"
    listing.write_text("# the first three\n" + "\n".join(plans[:3]) + "\n\n")
    # Two chunks into one folder: every row stays (xargs used to overwrite summary.csv).
    run = subprocess.run([CLI, "batch", "--files-from", str(listing), "--out", str(out), "-j", "2", "--svg",
                          "--geojson"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    run = subprocess.run([CLI, "batch"] + plans[3:] + ["--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    rows = list(csv.DictReader(open(out / "summary.csv")))
    assert [r["file"] for r in rows] == plans
    for p in plans[:3]:
        name = os.path.basename(p)[:-4]
        assert (out / (name + ".svg")).read_text().startswith("<svg") or "<svg" in (out / (name + ".svg")).read_text()
        assert json.load(open(out / (name + ".geojson")))["type"] == "FeatureCollection"
    # Resume after a lost report (a run killed before it was written): only that plan runs again.
    lost = out / (os.path.basename(plans[1])[:-4] + ".json")
    lost.unlink()
    kept = out / (os.path.basename(plans[0])[:-4] + ".json")
    before = kept.stat().st_mtime_ns
    run = subprocess.run([CLI, "batch"] + plans + ["--out", str(out), "--resume"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "resuming: 4 of 5 plans already done" in run.stderr
    assert kept.stat().st_mtime_ns == before and lost.exists()
    again = list(csv.DictReader(open(out / "summary.csv")))
    assert [r["file"] for r in again] == plans
    assert [r["guards"] for r in again] == [r["guards"] for r in rows]
    # An empty list is refused in one line.
    empty = tmp_path / "empty.txt"
    empty.write_text("# nothing\n")
    run = subprocess.run([CLI, "batch", "--files-from", str(empty), "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 1 and "no floor plans given" in run.stderr


def test_batch_progress_plain_line_in_a_log_and_a_bar_with_time_left_on_a_terminal(tmp_path):
    import pty
    import re
    import select
    plans = sorted(glob.glob(os.path.join(DATA, "agplib", "min-*.pol")))[:4]
    run = subprocess.run([CLI, "batch", *plans, "--out", str(tmp_path / "log"), "-j", "1", "--units", "m",
                          "--html"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    lines = [l for l in run.stderr.splitlines() if l.startswith("guardspeed batch:")]
    assert re.fullmatch(r"guardspeed batch: 4 / 4 done, 0 not proved or failed, in \d+ s", lines[-1]), lines
    assert "[" not in run.stderr  # no bar in a log
    for p in plans:  # --html and --units reach every plan's solve
        name = os.path.basename(p)[:-4]
        assert json.load(open(tmp_path / "log" / (name + ".json")))["input"]["units"] == "m"
        assert (tmp_path / "log" / (name + ".html")).read_text().startswith("<!DOCTYPE html>")
    master, slave = pty.openpty()
    proc = subprocess.Popen([CLI, "batch", *plans, "--out", str(tmp_path / "tty"), "-j", "1"],
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    seen = b""
    while True:
        ready, _, _ = select.select([master], [], [], 60)
        if not ready:
            break
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the other end closed
            break
        if not chunk:
            break
        seen += chunk
    assert proc.wait(60) == 0
    text = seen.decode()
    updates = [u for u in text.split("\r") if u.strip()]  # a terminal turns "\n" into "\r\n"
    assert any(re.search(r"\[#{6}\.{18}\] 1 / 4 done, 0 not proved or failed, about \d+ s left", u) for u in updates), text
    assert re.search(r"\[#{24}\] 4 / 4 done, 0 not proved or failed, in \d+ s", updates[-1]), text
