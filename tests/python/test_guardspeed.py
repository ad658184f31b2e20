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
