#!/usr/bin/env python3
"""Many buildings in one GIS file against one file per building (issue 25).

Places the shared AGPLIB plans of at most --max-vertices vertices side by side, cycling through
them, as BUILDINGS features of one GeoJSON FeatureCollection and one GeoPackage layer (written by
ogr2ogr), then times, in one run and alternating:
  - `guardspeed solve campus.geojson --json ...` (one call, one report with a row per building),
  - the same through the GeoPackage,
  - `guardspeed solve bNNN.geojson --json ...` for each building, one by one.
Checks that every building's guards and speed are the same either way and the totals their sums,
and prints a table (wall seconds, medians of --runs).

  benchmarks/gis_table.py build/guardspeed tests/data/polygons [--buildings 200] [--runs 3]
"""
import argparse
import decimal
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run(args):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if p.returncode not in (0, 2):
        sys.exit("failed: %s\n%s" % (" ".join(map(str, args)), p.stderr))
    return p.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("data")
    ap.add_argument("--buildings", type=int, default=200)
    ap.add_argument("--max-vertices", type=int, default=100)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    agplib = os.path.join(a.data, "agplib")
    rings = []
    for name in sorted(os.listdir(agplib)):
        if not name.endswith(".pol"):
            continue
        with open(os.path.join(agplib, name)) as f:
            if int(f.read().split()[0]) > a.max_vertices:
                continue
        r = json.loads(run([a.cli, "solve", os.path.join(agplib, name), "--json", "-", "-q", "--no-verify",
                            "--report", "full"]))
        if r["holes"]:
            continue
        rings.append((name[:-4], r["polygon"]))
    print("plans cycled: %d shared AGPLIB plans of at most %d vertices" % (len(rings), a.max_vertices),
          file=sys.stderr)
    with tempfile.TemporaryDirectory() as d:
        features, x0 = [], 0.0
        for k in range(a.buildings):
            name, ring = rings[k % len(rings)]
            xs = [p[0] for p in ring]
            shift = x0 - min(xs)
            coords = [[p[0] + shift, p[1]] for p in ring]
            coords.append(coords[0])
            features.append({"type": "Feature", "id": k, "properties": {"name": "b%03d_%s" % (k, name)},
                             "geometry": {"type": "Polygon", "coordinates": [coords]}})
            x0 += max(xs) - min(xs) + 10.0
        campus = os.path.join(d, "campus.geojson")
        crs = '"crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::25832"}}, '

        def text(feats):
            # Each coordinate as its double's exact decimal, so that the GeoJSON reader (exact
            # decimals) and GDAL (doubles) read the same rationals.
            out = []
            for f in feats:
                ring = ", ".join("[%s, %s]" % (decimal.Decimal(x), decimal.Decimal(y))
                                 for x, y in f["geometry"]["coordinates"][0])
                out.append('{"type": "Feature", "id": %d, "properties": %s, "geometry": {"type": "Polygon", '
                           '"coordinates": [[%s]]}}' % (f["id"], json.dumps(f["properties"]), ring))
            return '{"type": "FeatureCollection", %s"features": [\n%s\n]}\n' % (crs, ",\n".join(out))
        with open(campus, "w") as f:
            f.write(text(features))
        gpkg = os.path.join(d, "campus.gpkg")
        run(["ogr2ogr", "-f", "GPKG", gpkg, campus, "-nln", "buildings"])
        singles = []
        for k, feat in enumerate(features):
            p = os.path.join(d, "b%03d.geojson" % k)
            with open(p, "w") as f:
                f.write(text([feat]))
            singles.append(p)
        times = {"geojson": [], "gpkg": [], "singles": []}
        results = {}
        for _ in range(a.runs):
            for kind, path in [("geojson", campus), ("gpkg", gpkg)]:
                out = os.path.join(d, kind + ".json")
                t = time.perf_counter()
                run([a.cli, "solve", path, "--name-field", "name", "--json", out, "-q"])
                times[kind].append(time.perf_counter() - t)
                results[kind] = json.load(open(out))
            t = time.perf_counter()
            one = []
            for k, p in enumerate(singles):
                out = os.path.join(d, "one.json")
                run([a.cli, "solve", p, "--json", out, "-q"])
                r = json.load(open(out))
                one.append((r["guards_total"], r["speed_ratio"], r["verification"]["proved"]))
            times["singles"].append(time.perf_counter() - t)
        for kind in ["geojson", "gpkg"]:
            r = results[kind]
            mine = [(p["guards_total"], p["speed_ratio"], p["verification"]["proved"]) for p in r["plans"]]
            diff = [(k, m, o) for k, (m, o) in enumerate(zip(mine, one)) if m != o]
            assert not diff and len(mine) == len(one), (kind, diff[:5])
            assert [p["input"]["plan"] for p in r["plans"]] == [f["properties"]["name"] for f in features]
            assert r["total"]["guards_total"] == sum(g for g, _, _ in one)
            assert r["total"]["plans"] == a.buildings
        med = {k: statistics.median(v) for k, v in times.items()}
        vertices = sum(len(f["geometry"]["coordinates"][0]) - 1 for f in features)
        guards = results["geojson"]["total"]["guards_total"]
        print("| %d buildings (%d vertices, %d guards), wall s, median of %d | s | / one by one |" %
              (a.buildings, vertices, guards, a.runs))
        print("|---|---|---|")
        print("| `solve campus.geojson` (one call, a row per building) | %.2f | %.2f |" %
              (med["geojson"], med["geojson"] / med["singles"]))
        print("| `solve campus.gpkg` (GDAL, one call) | %.2f | %.2f |" % (med["gpkg"], med["gpkg"] / med["singles"]))
        print("| `solve bNNN.geojson`, %d calls one by one | %.2f | 1.00 |" % (a.buildings, med["singles"]))
        print("every building's guards, speed and verdict the same either way; totals the sums: yes")


if __name__ == "__main__":
    main()
