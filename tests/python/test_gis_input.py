"""Floor plans from GIS and CAD files (issue 25): the same plan written by third-party tools (GDAL's
ogr2ogr, GeoPandas, ezdxf) in GeoPackage, Shapefile, FlatGeobuf, GML, DXF, GeoJSON, WKT and CSV is
read as the same rings; a file of many plans is planned plan by plan; refusals are one line naming
the file, the feature and the problem; --gpkg round-trips through GDAL and GeoPandas (run by
ctest)."""
import json
import os
import shutil
import subprocess

import pytest

CLI = os.environ["GUARDSPEED_CLI"]
DATA = os.environ["GUARDSPEED_DATA"]
pytestmark = pytest.mark.skipif(shutil.which("ogr2ogr") is None or os.environ.get("GUARDSPEED_HAVE_GDAL") == "0",
                                reason="no GDAL (Debian packages gdal-bin, libgdal-dev)")

# A plan with two holes, every coordinate a small dyadic number (exact in doubles, so every
# format's writer keeps it).
OUTER = [(0, 0), (40, 0), (40, 24), (22, 24), (22, 12.5), (18, 12.5), (18, 24), (0, 24)]
HOLES = [[(4, 4), (4, 8), (8, 8), (8, 4)], [(28, 4), (28, 9.25), (34, 9.25), (34, 4)]]


def run(*args, code=0):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    assert p.returncode == code, (p.returncode, p.stdout, p.stderr)
    return p


def gdal_has(driver):
    return driver in run("ogrinfo", "--formats").stdout


def closed(ring):
    return [list(p) for p in ring] + [list(ring[0])]


def polygon_geojson(outer, holes, props=None, fid=None):
    f = {"type": "Feature", "properties": props or {},
         "geometry": {"type": "Polygon", "coordinates": [closed(outer)] + [closed(h) for h in holes]}}
    if fid is not None:
        f["id"] = fid
    return f


def collection(features, epsg=None):
    g = {"type": "FeatureCollection", "features": features}
    if epsg:
        g["crs"] = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::%d" % epsg}}
    return g


def normal(ring):
    """A ring as a rotation-free, orientation-free key: start at the smallest vertex, go the way
    whose second vertex is smaller."""
    pts = [tuple(p) for p in ring]
    if pts[0] == pts[-1]:
        pts = pts[:-1]
    i = pts.index(min(pts))
    pts = pts[i:] + pts[:i]
    back = [pts[0]] + pts[:0:-1]
    return tuple(min(pts, back, key=lambda r: r[1]))


def rings_of(path, *options):
    out = run(CLI, "solve", path, "--json", "-", "-q", "--no-merge", "--report", "full", *options).stdout
    r = json.loads(out)
    return normal(r["polygon"]), sorted(normal(h) for h in r["holes"]), r


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The plan in every format, each written by a tool that is not guardspeed."""
    d = tmp_path_factory.mktemp("formats")
    src = d / "plan.geojson"
    src.write_text(json.dumps(collection([polygon_geojson(OUTER, HOLES, {"name": "hall"})], 25832)))
    files = {"geojson": src}
    for name, driver in [("gpkg", "GPKG"), ("shp", "ESRI Shapefile"), ("fgb", "FlatGeobuf"), ("gml", "GML")]:
        if gdal_has(driver):
            run("ogr2ogr", "-f", driver, d / ("plan." + name), src)
            files[name] = d / ("plan." + name)
    geopandas = pytest.importorskip("geopandas")
    frame = geopandas.read_file(src)
    frame.to_file(d / "geopandas.gpkg", driver="GPKG")
    files["geopandas.gpkg"] = d / "geopandas.gpkg"
    ezdxf = pytest.importorskip("ezdxf")
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    for ring in [OUTER] + HOLES:
        msp.add_lwpolyline(ring, close=True, dxfattribs={"layer": "WALLS"})
    msp.add_line((1, 1), (3, 1), dxfattribs={"layer": "FURNITURE"})
    msp.add_text("Hall", dxfattribs={"layer": "TEXT"}).set_placement((10, 10))
    doc.saveas(d / "plan.dxf")
    files["dxf"] = d / "plan.dxf"
    (d / "plan.wkt").write_text("POLYGON(%s)" % ", ".join(
        "(%s)" % ", ".join("%s %s" % tuple(p) for p in closed(r)) for r in [OUTER] + HOLES))
    files["wkt"] = d / "plan.wkt"
    rows = "x,y\n" + "\n\n".join("\n".join("%s,%s" % p for p in r) for r in [OUTER] + HOLES) + "\n"
    (d / "plan.csv").write_text(rows)
    files["csv"] = d / "plan.csv"
    return files


def test_every_reader_returns_the_same_rings(written):
    want = rings_of(written["wkt"])[:2]
    assert len(want[1]) == 2
    seen = []
    for name, path in written.items():
        options = ["--layer", "WALLS"] if name == "dxf" else []
        outer, holes, report = rings_of(path, *options)
        assert (outer, holes) == want, name
        seen.append(name)
    assert {"geojson", "gpkg", "shp", "fgb", "geopandas.gpkg", "dxf", "wkt", "csv"} <= set(seen)


def test_the_layers_crs_gives_the_crs_and_units(written):
    for name in ["gpkg", "shp", "fgb", "geopandas.gpkg", "geojson"]:
        r = rings_of(written[name])[2]
        assert r["input"]["crs"] == "EPSG:25832", name
        assert r["input"]["units"] == "m", name
    r = rings_of(written["gpkg"])[2]
    assert r["input"]["format"] == "gdal"
    assert any("GPKG" in n for n in r["input"]["notes"])
    # A stated --crs wins over the input's.
    assert rings_of(written["gpkg"], "--crs", "EPSG:3857")[2]["input"]["crs"] == "EPSG:3857"


def one_line_error(path, *options):
    p = run(CLI, "solve", path, *options, code=1)
    assert p.stdout == "" and p.stderr.count("\n") == 1, p.stderr
    assert str(path) in p.stderr
    return p.stderr


def test_refusals_name_the_file_the_feature_and_the_problem(tmp_path, written):
    # A geographic CRS (degrees): refused, saying to project first.
    run("ogr2ogr", "-f", "GPKG", tmp_path / "wgs84.gpkg", written["geojson"], "-t_srs", "EPSG:4326", "-nln", "rooms")
    e = one_line_error(tmp_path / "wgs84.gpkg")
    assert "geographic CRS (EPSG:4326" in e and "layer rooms" in e and "project" in e
    if gdal_has("KML"):  # KML is always longitude/latitude
        run("ogr2ogr", "-f", "KML", tmp_path / "plan.kml", written["geojson"])
        assert "geographic CRS" in one_line_error(tmp_path / "plan.kml")
    # DXF: an open polyline on the walls' layer, no such layer, no closed outline, crossing rooms.
    assert "an open line or polyline" in one_line_error(written["dxf"]) and "on layer FURNITURE" in \
        one_line_error(written["dxf"])
    assert "no layer 'ROOF' in the drawing (layers: FURNITURE, TEXT, WALLS)" in \
        one_line_error(written["dxf"], "--layer", "ROOF")
    assert "no closed outline on layer TEXT" in one_line_error(written["dxf"], "--layer", "TEXT")
    ezdxf = pytest.importorskip("ezdxf")
    doc = ezdxf.new("R2010")
    a = doc.modelspace().add_lwpolyline([(0, 0), (10, 0), (10, 10), (0, 10)], close=True)
    b = doc.modelspace().add_lwpolyline([(5, 5), (15, 5), (15, 15), (5, 15)], close=True)
    doc.saveas(tmp_path / "overlap.dxf")
    e = one_line_error(tmp_path / "overlap.dxf")
    assert "outlines %s and %s cross or touch (overlapping rooms)" % (b.dxf.handle, a.dxf.handle) in e
    # A layer that is not there, a field that is not there, a feature that is not there.
    assert "no layer 'nope' (layers: plan)" in one_line_error(written["gpkg"], "--layer", "nope")
    assert "no field 'storey'" in one_line_error(written["gpkg"], "--name-field", "storey")
    assert "no plan named 'x' (--feature; the plans: 1)" in one_line_error(written["gpkg"], "--feature", "x")
    # Points are not floor plans.
    (tmp_path / "points.geojson").write_text(json.dumps(collection(
        [{"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1, 2]}}], 25832)))
    run("ogr2ogr", "-f", "GPKG", tmp_path / "points.gpkg", tmp_path / "points.geojson")
    assert "feature 1: a Point, not a polygon" in one_line_error(tmp_path / "points.gpkg")


def buildings(count):
    """`count` buildings side by side, each a shared test plan (integer-coordinate rooms)."""
    feats = []
    for k in range(count):
        w = 10 + k % 7
        outer = [(0, 0), (w, 0), (w, 6), (w // 2 + 1, 6), (w // 2 + 1, 3), (w // 2, 3), (w // 2, 6), (0, 6)]
        x0 = 30 * k
        feats.append(polygon_geojson([(x + x0, y) for x, y in outer], [], {"name": "b%03d" % k}, fid=k))
    return feats


def test_a_file_of_many_plans_is_planned_plan_by_plan(tmp_path):
    feats = buildings(12)
    src = tmp_path / "campus.geojson"
    src.write_text(json.dumps(collection(feats, 25832)))
    run("ogr2ogr", "-f", "GPKG", tmp_path / "campus.gpkg", src, "-nln", "buildings")
    for path in [src, tmp_path / "campus.gpkg"]:
        p = run(CLI, "solve", path, "--name-field", "name", "--json", tmp_path / "all.json")
        rows = [l.split() for l in p.stdout.splitlines() if l.startswith("  b")]
        assert [r[0] for r in rows] == ["b%03d" % k for k in range(12)]
        report = json.load(open(tmp_path / "all.json"))
        assert report["schema"] == "guardspeed-plans/1" and len(report["plans"]) == 12
        # Each plan as planned on its own file, and the totals their sums.
        guards = 0
        for k in [0, 5, 11]:
            one = tmp_path / ("one%d.geojson" % k)
            one.write_text(json.dumps(collection([feats[k]])))
            alone = json.loads(run(CLI, "solve", one, "--json", "-", "-q").stdout)
            mine = report["plans"][k]
            assert mine["input"]["plan"] == "b%03d" % k
            assert (mine["guards_total"], mine["speed_ratio"]) == (alone["guards_total"], alone["speed_ratio"])
        guards = sum(p["guards_total"] for p in report["plans"])
        assert report["total"]["guards_total"] == guards
        assert report["total"]["proved"] == 12 and report["total"]["verdict"] == "proved"
        total = [l.split() for l in p.stdout.splitlines() if l.startswith("  total")][0]
        assert int(total[2]) == guards
        # --feature picks one: the plain report.
        one = json.loads(run(CLI, "solve", path, "--name-field", "name", "--feature", "b007", "--json", "-", "-q").stdout)
        assert one["schema"] == "guardspeed-report/1" and one["input"]["plan"] == "b007"
    # --where (through GDAL) plans the features that match.
    p = run(CLI, "solve", tmp_path / "campus.gpkg", "--name-field", "name", "--where", "name IN ('b003', 'b004')")
    assert [l.split()[0] for l in p.stdout.splitlines() if l.startswith("  b")] == ["b003", "b004"]
    assert "no feature matches --where" in one_line_error(tmp_path / "campus.gpkg", "--where", "name = 'x'")
    assert "bad --where" in one_line_error(tmp_path / "campus.gpkg", "--where", "name ==== 3")
    assert "add --format gdal" in one_line_error(src, "--where", "name = 'b001'")
    # batch: each plan a row FILE#NAME, with its own numbers.
    run(CLI, "batch", src, tmp_path / "campus.gpkg", "--name-field", "name", "--out", tmp_path / "out", "-q")
    import csv
    rows = list(csv.DictReader(open(tmp_path / "out" / "summary.csv")))
    assert [r["file"] for r in rows] == ["%s#b%03d" % (f, k) for f in [src, tmp_path / "campus.gpkg"] for k in range(12)]
    assert [int(r["guards"]) for r in rows[:12]] == [p["guards_total"] for p in report["plans"]]
    assert all(r["exit_code"] == "0" for r in rows)
    # The commands that plan one refuse a file of many in one line, naming how to pick one.
    p = run(CLI, "verify", src, code=1)
    assert "holds 12 plans" in p.stderr and "--feature" in p.stderr and p.stderr.count("\n") == 1
    p = run(CLI, "solve", src, "--svg", tmp_path / "x.svg", code=1)
    assert "--svg draws one" in p.stderr and not (tmp_path / "x.svg").exists()


def test_multipolygon_parts_and_wkt_parts_are_plans(tmp_path):
    wkt = tmp_path / "two.wkt"
    wkt.write_text("MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((10 0, 14 0, 12 3, 10 0)))")
    report = json.loads(run(CLI, "solve", wkt, "--json", "-", "-q").stdout)
    assert [p["input"]["plan"] for p in report["plans"]] == ["1", "2"]
    mp = tmp_path / "mp.geojson"
    mp.write_text(json.dumps({"type": "Feature", "id": "wing", "properties": {}, "geometry": {
        "type": "MultiPolygon", "coordinates": [[closed(OUTER)], [closed([(50, 0), (60, 0), (55, 8)])]]}}))
    report = json.loads(run(CLI, "solve", mp, "--json", "-", "-q").stdout)
    assert [p["input"]["plan"] for p in report["plans"]] == ["wing.1", "wing.2"]
    assert json.loads(run(CLI, "solve", mp, "--feature", "wing.2", "--json", "-", "-q").stdout)["input"]["n"] == 3


# The cell plan, and a delivered static cover (its guards, patrols and proof pieces as layers).
@pytest.mark.parametrize("extra", [[], ["--max-speed-ratio", "0"]], ids=["cells", "static-cover"])
def test_gpkg_output_round_trips_through_gdal_and_geopandas(tmp_path, written, extra):
    geopandas = pytest.importorskip("geopandas")
    out, gj = tmp_path / "plan_out.gpkg", tmp_path / "plan_out.geojson"
    run(CLI, "solve", written["gpkg"], "-q", "--gpkg", out, "--geojson", gj, *extra)
    g = json.load(open(gj))
    assert ("cover_piece" in {f["properties"]["kind"] for f in g["features"]}) == bool(extra)
    layers = run("ogrinfo", "-q", out).stdout
    kinds = []
    for f in g["features"]:
        if f["properties"]["kind"] not in kinds:
            kinds.append(f["properties"]["kind"])
    for kind in kinds:
        name = kind if kind == "floor_plan" else kind + "s"
        assert name in layers, (name, layers)
        frame = geopandas.read_file(out, layer=name)
        want = [f for f in g["features"] if f["properties"]["kind"] == kind]
        assert len(frame) == len(want)
        assert list(frame["feature_id"]) == [f["id"] for f in want]
        assert frame.crs.to_epsg() == 25832
        for (_, row), f in zip(frame.iterrows(), want):
            geom = row.geometry.__geo_interface__
            assert geom["type"] == f["geometry"]["type"]
            assert json.loads(json.dumps(geom["coordinates"])) == f["geometry"]["coordinates"]  # exact doubles
            if kind == "cell":
                assert row["pieces"] == f["properties"]["pieces"]
                assert bool(row["in_plan"]) == f["properties"]["in_plan"]
            if kind in ("static_guard", "patrol", "cover_piece"):
                assert row["guard"] == f["properties"]["guard"]
    # The GeoPackage converts on to Shapefile and FlatGeobuf.
    run("ogr2ogr", "-f", "ESRI Shapefile", tmp_path / "cells.shp", out, "cells")
    run("ogr2ogr", "-f", "FlatGeobuf", tmp_path / "cells.fgb", out, "cells")


def test_python_solve_plans_and_feature(written):
    import guardspeed
    campus = os.path.join(os.path.dirname(os.environ["GUARDSPEED_OFFICE"]), "campus.geojson")
    reports = guardspeed.solve_plans(campus, name_field="name")
    assert [r["input"]["plan"] for r in reports] == ["library", "lab", "gym"]
    assert all(r["input"]["crs"] == "EPSG:25832" and r["speed_unit"] == "m/s" for r in reports)
    cli = json.loads(run(CLI, "solve", campus, "--name-field", "name", "--json", "-", "-q").stdout)
    assert [r["guards_total"] for r in reports] == [p["guards_total"] for p in cli["plans"]]
    assert guardspeed.solve(campus, name_field="name", feature="lab")["guards_total"] == reports[1]["guards_total"]
    with pytest.raises(ValueError, match="holds 3 plans"):
        guardspeed.solve(campus)
    # A GeoPackage through the plugin beside the module.
    assert len(guardspeed.solve_plans(written["gpkg"])) == 1
