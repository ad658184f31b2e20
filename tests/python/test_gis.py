"""The GeoJSON output through GDAL (Debian's gdal-bin), as GIS users take it (issue 25): GeoPackage,
Shapefile and FlatGeobuf conversions succeed and keep every feature, its cell's pieces, and the
CRS given with --crs (run by ctest)."""
import json
import os
import shutil
import subprocess

import pytest

CLI = os.environ["GUARDSPEED_CLI"]
OFFICE = os.environ["GUARDSPEED_OFFICE"]
pytestmark = pytest.mark.skipif(shutil.which("ogr2ogr") is None, reason="no GDAL (Debian package gdal-bin)")


def run(*args):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def plan(tmp_path, *options):
    out = tmp_path / "office.geojson"
    run(CLI, "solve", OFFICE, "-q", "--geojson", out, *options)
    return out, json.load(open(out))


def test_geopackage_keeps_every_feature_and_the_crs(tmp_path):
    src, g = plan(tmp_path, "--crs", "EPSG:25832")
    ids = [f["id"] for f in g["features"]]
    assert len(set(ids)) == len(ids)  # unique feature ids: GDAL's FIDs
    run("ogr2ogr", "-f", "GPKG", tmp_path / "office.gpkg", src)
    info = run("ogrinfo", "-so", tmp_path / "office.gpkg", "office")
    assert "Feature Count: %d" % len(g["features"]) in info
    assert 'ID["EPSG",25832]' in info
    rows = run("ogrinfo", "-q", "-al", "-where", "kind = 'cell'", tmp_path / "office.gpkg")
    cells = [f for f in g["features"] if f["properties"]["kind"] == "cell"]
    assert rows.count("pieces (String) = ") == len(cells)
    for c in cells:
        assert "pieces (String) = %s\n" % c["properties"]["pieces"] in rows


def test_without_a_crs_none_is_claimed(tmp_path):
    src, g = plan(tmp_path)
    assert "crs" not in g
    run("ogr2ogr", "-f", "GPKG", tmp_path / "plain.gpkg", src)


def test_shapefile_and_flatgeobuf_keep_the_cells_and_their_pieces(tmp_path):
    src, g = plan(tmp_path, "--crs", "EPSG:3857")
    report = json.loads(run(CLI, "solve", OFFICE, "--json", "-", "-q"))
    run("ogr2ogr", "-f", "ESRI Shapefile", tmp_path / "cells.shp", src, "-where", "kind = 'cell'", "-nlt", "POLYGON")
    rows = run("ogrinfo", "-q", "-al", tmp_path / "cells.shp")
    for c in report["cells"]:
        assert "pieces (String) = %s\n" % ",".join(map(str, c["pieces"])) in rows
    assert "Web_Mercator" in open(tmp_path / "cells.prj").read()  # the ESRI name of EPSG:3857
    run("ogr2ogr", "-f", "FlatGeobuf", tmp_path / "office.fgb", src, "-nlt", "GEOMETRY")
    assert "Feature Count: %d" % len(g["features"]) in run("ogrinfo", "-so", tmp_path / "office.fgb", "office")
