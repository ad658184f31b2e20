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


# A delivered static cover (office at cap 0) and a mixed plan with patrols and mobile cells
# (randsimple-200-1): the GeoJSON's guards are the delivered plan's, not the cell plan's.
@pytest.mark.parametrize("path,extra", [
    (OFFICE, ["--max-speed-ratio", "0"]),
    (os.path.join(DATA, "agplib/randsimple-200-1.pol"), ["--max-speed-ratio", "1e12", "--plan", "fewest"])],
    ids=["static-cover", "mixed"])
def test_geojson_of_a_delivered_cover_has_the_covers_guards(path, extra):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "plan.geojson")
        subprocess.run([CLI, "solve", path, "--geojson", out, "--json", os.path.join(tmp, "r.json"), "-q"] + extra,
                       check=True)
        g = json.load(open(out))
        r = json.load(open(os.path.join(tmp, "r.json")))
        c = r["static_cover"]
        assert c["delivered"] and r["plan_kind"] in ("static-cover", "mixed")
        by_kind = {}
        for f in g["features"]:
            by_kind.setdefault(f["properties"]["kind"], []).append(f)
        assert by_kind["floor_plan"][0]["properties"]["plan_kind"] == r["plan_kind"]
        statics = by_kind.get("static_guard", [])
        hubs = by_kind.get("hub", [])
        patrols = by_kind.get("patrol", [])
        assert len(statics) + len(hubs) + len(patrols) == r["guards_total"]
        assert len(statics) == len(c["guards"]) and len(patrols) == len(c["patrols"])
        assert len(hubs) == len(c["mobile_cells"])
        # The static guards stand where the cover's do; the hubs are those of its mobile cells.
        assert [f["geometry"]["coordinates"] for f in statics] == [guard["position"] for guard in c["guards"]]
        assert sorted(f["properties"]["cell"] for f in hubs) == sorted(c["mobile_cells"])
        in_plan = [f["properties"]["cell"] for f in by_kind["cell"] if f["properties"]["in_plan"]]
        assert sorted(in_plan) == sorted(c["mobile_cells"])
        # Every piece of the proof, each seen by one of the plan's static guards or patrols.
        pieces = by_kind["cover_piece"]
        assert len(pieces) == c["proof_pieces"]
        ids = {f["properties"]["guard"]: f for f in statics + patrols}
        assert len(ids) == len(statics) + len(patrols)
        held = {}
        for f in pieces:
            assert f["properties"]["guard"] in ids
            held[f["properties"]["guard"]] = held.get(f["properties"]["guard"], 0) + 1
        for gid, f in ids.items():
            assert f["properties"]["cover_pieces"] == held.get(gid, 0) > 0
        if "mixed" in r["plan_kind"]:
            assert patrols and hubs  # this plan has both: the test sees each kind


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
