"""Every report the CLI writes for the test plans validates against docs/report.schema.json, and the
GeoJSON output is valid GeoJSON whose floor plan the tool reads back (run by ctest)."""
import json
import os
import subprocess
import tempfile

import jsonschema
import pytest

CLI = os.environ["GUARDSPEED_CLI"]
DATA = os.environ["GUARDSPEED_DATA"]
OFFICE = os.environ["GUARDSPEED_OFFICE"]
SCHEMA = json.load(open(os.environ["GUARDSPEED_SCHEMA"]))

PLANS = [OFFICE] + [os.path.join(DATA, f) for f in (
    "agplib/randsimple-200-1.pol", "agplib/random-100-1.pol", "ipa_csv/skimage-horse.csv",
    "sbd_cgal_poly/srpg_iso0000143.poly", "office_like/simple_200_1.graphml.xz",
    "with_holes/gB_simple-simple_25_100v-10h_1.pol")]
VARIANTS = [[], ["--no-merge"], ["--no-verify"], ["--no-replan"], ["--max-speed-ratio", "0"],
            ["--merge", "greedy"], ["--plan", "cover"], ["--plan", "cover", "--cover-max-vertices", "10"],
            ["--report", "cells"], ["--report", "summary"], ["--report", "summary", "--plan", "cover"],
            ["--units", "ft", "--crs", "EPSG:2263"]]


def report(path, extra):
    out = subprocess.run([CLI, "solve", path, "--json", "-"] + extra, capture_output=True, text=True)
    assert out.returncode in (0, 2), out.stderr
    return json.loads(out.stdout)


@pytest.mark.parametrize("path", PLANS)
@pytest.mark.parametrize("extra", VARIANTS, ids=lambda v: " ".join(v) or "default")
def test_report_validates(path, extra):
    jsonschema.validate(report(path, extra), SCHEMA)


def test_orthogonal_report_validates():
    r = report(os.path.join(DATA, "agplib/random-100-1.pol"), ["--partition-rule", "orthogonal"])
    jsonschema.validate(r, SCHEMA)
    assert r["bounds"]["orthogonal"] == 25


def test_geojson_features_and_floor_plan_read_back():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "plan.geojson")
        subprocess.run([CLI, "solve", OFFICE, "--geojson", out, "--json", os.path.join(tmp, "r.json"), "-q"],
                       check=True)
        g = json.load(open(out))
        r = json.load(open(os.path.join(tmp, "r.json")))
        assert g["type"] == "FeatureCollection"
        kinds = {}
        for f in g["features"]:
            assert f["type"] == "Feature" and "kind" in f["properties"]
            kinds[f["properties"]["kind"]] = kinds.get(f["properties"]["kind"], 0) + 1
            geom = f["geometry"]
            if geom["type"] == "Polygon":
                for ring in geom["coordinates"]:
                    assert len(ring) >= 4 and ring[0] == ring[-1]  # closed rings (RFC 7946)
        assert kinds["floor_plan"] == 1
        assert kinds["piece"] == len(r["pieces"])
        assert kinds["cell"] == len(r["cells"])
        assert kinds.get("static_guard", 0) + kinds.get("hub", 0) == r["guards_total"]
        # The floor plan feature, on its own, is a floor plan the tool reads: the same plan.
        plan = next(f for f in g["features"] if f["properties"]["kind"] == "floor_plan")
        alone = os.path.join(tmp, "floor.geojson")
        json.dump({"type": "Feature", "geometry": plan["geometry"], "properties": {}}, open(alone, "w"))
        again = report(alone, [])
        assert again["input"]["n"] == r["input"]["n"]
        assert again["polygon"] == r["polygon"]
        assert again["guards_total"] == r["guards_total"]


def test_decimals_round_trip():
    # 9.8 is 49/5 exactly; the report prints the nearest double, 9.8, not 9.799999999999999.
    with tempfile.TemporaryDirectory() as tmp:
        wkt = os.path.join(tmp, "room.wkt")
        open(wkt, "w").write("POLYGON((0 0, 9.8 0, 9.8 4.1, 0.3 4.1, 0 0))")
        r = report(wkt, [])
        assert [9.8, 0.0] in r["polygon"] and [9.8, 4.1] in r["polygon"]


def test_one_part_multipolygons_are_read_and_many_parts_are_plans():
    with tempfile.TemporaryDirectory() as tmp:
        one = os.path.join(tmp, "one.geojson")
        json.dump({"type": "MultiPolygon", "coordinates": [[[[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]]]}, open(one, "w"))
        assert report(one, [])["input"]["n"] == 4
        wkt = os.path.join(tmp, "one.wkt")
        open(wkt, "w").write("MULTIPOLYGON(((0 0, 4 0, 4 3, 0 3, 0 0)))")
        assert report(wkt, [])["input"]["n"] == 4
        two = os.path.join(tmp, "two.wkt")
        open(two, "w").write("MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)), ((5 5, 6 5, 6 6, 5 5)))")
        out = subprocess.run([CLI, "solve", two], capture_output=True, text=True)
        assert out.returncode == 0 and "(wkt, 2 plans)" in out.stdout
        # The commands that plan one refuse it in one line, saying how to pick a part.
        out = subprocess.run([CLI, "verify", two], capture_output=True, text=True)
        assert out.returncode == 1 and "holds 2 plans (1, 2)" in out.stderr and out.stderr.count("\n") == 1
        assert report(two, ["--feature", "2"])["input"]["plan"] == "2"


def test_a_file_of_many_plans_gives_a_plans_report_that_validates():
    plans_schema = json.load(open(os.path.join(os.path.dirname(os.environ["GUARDSPEED_SCHEMA"]), "plans.schema.json")))
    with tempfile.TemporaryDirectory() as tmp:
        two = os.path.join(tmp, "two.wkt")
        open(two, "w").write("MULTIPOLYGON(((0 0, 4 0, 4 3, 2 1, 0 3, 0 0)), ((5 5, 6 5, 6 6, 5 5)))")
        r = report(two, [])
        resolver = jsonschema.RefResolver(SCHEMA["$id"], SCHEMA, store={SCHEMA["$id"]: SCHEMA})
        jsonschema.validate(r, plans_schema, resolver=resolver)
        assert [p["input"]["plan"] for p in r["plans"]] == ["1", "2"]
        assert r["total"]["guards_total"] == sum(p["guards_total"] for p in r["plans"])
        broken = dict(r, total=dict(r["total"], verdict="maybe"))
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(broken, plans_schema, resolver=resolver)
