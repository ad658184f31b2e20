"""The Python module: solve a file and a list of points, errors as ValueError (run by ctest)."""
import json
import math
import os
import subprocess

import pytest

import guardspeed

OFFICE = os.environ["GUARDSPEED_OFFICE"]
CLI = os.environ["GUARDSPEED_CLI"]


def test_version_is_the_cli_version():
    out = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "guardspeed " + guardspeed.__version__


def test_solve_returns_the_json_report():
    r = guardspeed.solve(OFFICE, evader_speed=2.0)
    assert r["schema"] == "guardspeed-report/1"
    assert r["evader_speed"] == 2.0
    assert r["guards_total"] <= r["partition_guards_total"]
    assert math.isclose(r["guard_speed"], 2.0 * r["speed_ratio"])
    assert r["verification"]["handover"] == "proved"
    assert all(c["verification"]["status"] == "proved" for c in r["cells"])
    # The same report the CLI writes (timings aside).
    cli = json.loads(subprocess.run([CLI, "solve", OFFICE, "--evader-speed", "2", "--json", "-"],
                                    capture_output=True, text=True, check=True).stdout)
    for key in ("guards_total", "speed_ratio", "partition_guards_total", "cells", "pieces"):
        assert r[key] == cli[key], key


def test_static_cover_plan():
    r = guardspeed.solve(OFFICE, plan="cover")
    assert r["plan_kind"] == "static-cover" and r["static_cover"]["delivered"]
    c = r["static_cover"]
    assert c["verdict"] == "proved" and c["check"] == "passed"
    assert r["guards_total"] == len(c["guards"]) and r["speed_ratio"] == 0
    assert r["bounds"]["static_lower"] == c["lower_bound"] <= r["guards_total"] < r["cell_guards_total"]
    assert r["bounds"]["static_gap"] == r["guards_total"] - c["lower_bound"]
    # Every guard holds a share of the proof, and the shares add up to the floor's area.
    assert all(g["pieces"] > 0 for g in c["guards"])
    ring = r["polygon"]
    area = sum(ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1] for i in range(len(ring))) / 2
    assert math.isclose(sum(g["area"] for g in c["guards"]), area, rel_tol=1e-9)
    # The cells stay the default where guards may move.
    assert guardspeed.solve(OFFICE)["plan_kind"] == "cells"
    with pytest.raises(ValueError, match="unknown --plan"):
        guardspeed.solve(OFFICE, plan="bogus")


def test_solve_polygon_takes_points_in_either_orientation():
    h1 = [(0, 0), (10, 0), (10, 6), (6, 1), (3, 1), (0, 4)]  # ORACLES H1: V_g*/V_e = 2/5
    a = guardspeed.solve_polygon(h1)
    b = guardspeed.solve_polygon(list(reversed(h1)))
    assert math.isclose(a["speed_ratio"], 0.4, rel_tol=1e-9)
    assert a["speed_ratio"] == b["speed_ratio"] and a["guards_total"] == b["guards_total"] == 1
    static = guardspeed.solve_polygon(h1, max_speed_ratio=0)
    assert static["speed_ratio"] == 0 and static["guards_total"] >= 2


def test_solve_polygon_takes_holes():
    room = [(0, 0), (30, 0), (30, 20), (0, 20)]
    pillars = [[(5, 5), (8, 5), (8, 8), (5, 8)], [(20, 10), (24, 10), (22, 14)]]
    r = guardspeed.solve_polygon(room, holes=pillars)
    assert r["input"]["holes"] == 2 and r["input"]["n"] == 11 and len(r["holes"]) == 2
    assert len(r["hole_cuts"]) == 2
    assert r["verification"]["handover"] == "proved"
    assert r["guards_total"] <= r["bounds"]["holes_cut"] == (11 + 4) // 3
    with pytest.raises(ValueError, match="hole 1 lies outside the outer ring"):
        guardspeed.solve_polygon(room, holes=[[(40, 40), (41, 40), (41, 41)]])


@pytest.mark.parametrize("points, message", [
    ([(0, 0), (1, 0)], "3"),
    ([(0, 0), (1, 1), (1, 0), (0, 1)], "intersect"),
    ([(0, 0), (1, 0), (float("nan"), 1)], "finite"),
])
def test_bad_polygons_raise_value_error(points, message):
    with pytest.raises(ValueError, match=message):
        guardspeed.solve_polygon(points)


def test_bad_options_and_files_raise_value_error():
    with pytest.raises(ValueError, match="evader-speed"):
        guardspeed.solve(OFFICE, evader_speed=-1)
    with pytest.raises(ValueError, match="unknown merge method"):
        guardspeed.solve(OFFICE, merge="best")
    with pytest.raises(ValueError, match="cannot open"):
        guardspeed.solve(os.path.join(os.path.dirname(OFFICE), "no-such-plan.wkt"))


# ---- a package that scales out (issue 26) -------------------------------------------------------

def _plans():
    data = os.environ["GUARDSPEED_DATA"]
    return [OFFICE, os.path.join(data, "agplib", "min-8-1.pol"), os.path.join(data, "agplib", "randsimple-20-1.pol")]


def test_the_functions_pickle_and_keep_their_docs():
    import pickle
    for f in (guardspeed.solve, guardspeed.solve_plans, guardspeed.solve_polygon):
        assert pickle.loads(pickle.dumps(f)) is f
        assert f.__doc__ and "time_limit" in (guardspeed.solve.__doc__ or "")
    assert guardspeed.__all__ == ["solve", "solve_plans", "solve_polygon", "__version__"]


def test_a_process_pool_gives_the_same_reports():
    import concurrent.futures
    import functools
    import multiprocessing
    alone = [guardspeed.solve(p, threads=1)["guards_total"] for p in _plans()]
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        assert [r["guards_total"] for r in pool.map(functools.partial(guardspeed.solve, threads=1), _plans())] == alone
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        assert [r["guards_total"] for r in pool.map(guardspeed.solve, _plans())] == alone


def test_dask_distributed_runs_it_in_worker_processes():
    distributed = pytest.importorskip("distributed")  # Debian's python3-distributed
    alone = [guardspeed.solve(p, threads=1)["guards_total"] for p in _plans()]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            futures = [client.submit(guardspeed.solve, p, threads=1, pure=False) for p in _plans()]
            assert [f.result(timeout=120)["guards_total"] for f in futures] == alone


def test_path_objects_and_bad_threads():
    import pathlib
    assert guardspeed.solve(pathlib.Path(OFFICE))["guards_total"] > 0
    with pytest.raises(ValueError, match="threads"):
        guardspeed.solve(OFFICE, threads=-1)


@pytest.mark.parametrize("name", ["randsimple-100-1.pol", "randsimple-500-1.pol"])
def test_front_csv_caps_round_trip(name):
    """Every point of the front, read from its CSV text, is the plan solve gives at that cap (with
    --plan fewest for a mixed plan): the same guards, kind and proved speed."""
    import csv
    import io
    plan = os.path.join(os.environ["GUARDSPEED_DATA"], "agplib", name)
    rows = list(csv.DictReader(io.StringIO(subprocess.run([CLI, "front", plan, "--csv", "-", "-q"],
                                                          capture_output=True, text=True, check=True).stdout)))
    points = json.loads(subprocess.run([CLI, "front", plan, "--json", "-", "-q"], capture_output=True, text=True,
                                       check=True).stdout)["front"]
    assert len(rows) == len(points) >= 2
    if name.startswith("randsimple-500"):
        assert sum(r["plan"] == "mixed" for r in rows) >= 2  # the front goes through mixed plans
        assert rows[0]["plan"] == "static-cover"
    for row, p in zip(rows, points):
        assert float(row["max_speed_ratio"]) == p["max_speed_ratio"]  # not rounded to 6 digits
        assert float(row["speed_ratio"]) == p["speed_ratio"] and row["plan"] == p["plan"]
        again = guardspeed.solve(plan, max_speed_ratio=float(row["max_speed_ratio"]),
                                 plan="fewest" if row["plan"] == "mixed" else "auto")
        assert again["guards_total"] == int(row["guards"])
        assert again["plan_kind"] == row["plan"]
        assert again["speed_ratio"] == float(row["speed_ratio"])


def test_guardspeed_dask_gathers_rows_as_batch_does(tmp_path):
    """guardspeed.dask.solve_many on a 2-worker LocalCluster: the same rows as `guardspeed batch`
    (every column but the time and the report's path), failures included, and the same reports;
    a file of many plans (examples/campus.geojson) a row per plan, FILE#NAME, as batch gives them."""
    distributed = pytest.importorskip("distributed")
    import csv
    import guardspeed.dask
    campus = os.path.join(os.path.dirname(OFFICE), "campus.geojson")
    singles = _plans()[:6]
    plans = singles + [campus, os.path.normpath(os.path.join(os.environ["GUARDSPEED_DATA"], "..", "nested_hole.wkt"))]
    batch = subprocess.run([CLI, "batch", *plans, "--out", str(tmp_path / "batch"), "-j", "2", "-q"],
                           capture_output=True, text=True)
    assert batch.returncode == 2, batch.stderr  # the nested hole
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            rows = guardspeed.dask.solve_many(plans, client, out=tmp_path / "dask")
    names = [p["input"]["plan"] for p in guardspeed.solve_plans(campus, threads=1)]
    assert len(names) > 1
    assert [r["file"] for r in rows] == singles + [campus + "#" + n for n in names] + plans[-1:]
    assert rows[-1]["exit_code"] == 1 and "lies inside hole 1" in rows[-1]["error"] and rows[-1]["report"] is None
    mine = list(csv.DictReader(open(tmp_path / "dask" / "summary.csv")))
    theirs = list(csv.DictReader(open(tmp_path / "batch" / "summary.csv")))
    assert list(mine[0].keys()) == list(theirs[0].keys())
    assert [a["file"] for a in mine] == [b["file"] for b in theirs]
    for a, b in zip(mine, theirs):
        for key in a:
            if key in ("ms", "report"):
                continue
            if key in ("speed_ratio", "guard_speed") and a[key]:
                assert float(a[key]) == float(b[key]), (a["file"], key)
            else:
                assert a[key] == b[key], (a["file"], key, a[key], b[key])
        if b["report"]:
            ra, rb = json.load(open(a["report"])), json.load(open(b["report"]))
            if "#" in a["file"]:  # batch's report of the file holds every plan; dask's one each
                assert rb["schema"] == "guardspeed-plans/1" and a["report"].endswith("#%s.json" % ra["input"]["plan"])
                rb = next(p for p in rb["plans"] if p["input"]["plan"] == ra["input"]["plan"])
            ra.pop("timings_ms"), rb.pop("timings_ms")
            assert ra == rb
    assert guardspeed.dask.plans_in(os.path.dirname(plans[0]))  # a folder lists its plans


def test_units_and_crs_are_labels_in_the_report():
    r = guardspeed.solve(OFFICE, units="m", crs="EPSG:25832", threads=1)
    assert r["input"]["units"] == "m" and r["input"]["crs"] == "EPSG:25832"
    plain = guardspeed.solve(OFFICE, threads=1)
    assert "units" not in plain["input"] and plain["guards_total"] == r["guards_total"]
    assert guardspeed.solve_polygon([(0, 0), (4, 0), (4, 3), (0, 3)], units="ft")["input"]["units"] == "ft"
    with pytest.raises(ValueError, match="--units"):
        guardspeed.solve(OFFICE, units="furlong")
    with pytest.raises(ValueError, match="--crs must be EPSG"):
        guardspeed.solve(OFFICE, crs="WGS84")
