#!/usr/bin/env python3
"""guardspeed-check: re-checks a guardspeed certificate (`guardspeed verify --certificate`) against
its floor plan, independently of guardspeed: Python's fractions only, its own readers, its own exact
predicates, rational bounds for square roots. Nothing is imported from, or shared with, the C++ core.

    checker/guardspeed_check.py CERTIFICATE.json FLOOR_PLAN [--quiet]

One line per guard cell, then a verdict: VERIFIED (exit 0), REFUTED (exit 1: a claim is false or
unsupported; the line says which), INCOMPLETE (exit 2: every claim checked holds, but some claim
is beyond this checker). Cell plans, static covers and mixed plans are re-checked, holes included.
README.md maps each check to docs/proof.md and docs/static_cover.md.
"""
import hashlib
import json
import lzma
import math
import re
import sys
import xml.etree.ElementTree as ET
from fractions import Fraction as F

# ---------------------------------------------------------------------------------------------
# Readers (the formats of docs: .pol, .poly, .wkt, .geojson/.json, .csv, .graphml[.xz])
# ---------------------------------------------------------------------------------------------


class Refuted(Exception):
    pass


def num(token):
    t = token.strip()
    if not re.fullmatch(r"[-+]?(\d+(/\d+)?|\d*\.?\d+([eE][-+]?\d+)?|\d+\.\d*([eE][-+]?\d+)?)", t):
        raise Refuted("not a number: %r" % t[:40])
    return F(t)


def read_counted(text):
    toks = text.split()
    n = int(toks[0])
    pts = [(num(toks[1 + 2 * i]), num(toks[2 + 2 * i])) for i in range(n)]
    at = 1 + 2 * n
    holes = []
    if at < len(toks):
        h = int(toks[at])
        at += 1
        for _ in range(h):
            m = int(toks[at])
            holes.append([(num(toks[at + 1 + 2 * i]), num(toks[at + 2 + 2 * i])) for i in range(m)])
            at += 1 + 2 * m
    return pts, holes


def wkt_polygons(t, dims):
    """The polygons of a WKT body: for POLYGON one, for MULTIPOLYGON each part, as lists of rings."""
    multi = t.lstrip().upper().startswith("MULTI")
    polys, depth, rings, body = [], 0, [], ""
    for ch in t:
        if ch == "(":
            depth += 1
            body = ""
        elif ch == ")":
            if body.strip():
                pts = []
                for pair in body.split(","):
                    vals = pair.split()
                    if len(vals) != dims:
                        raise Refuted("WKT coordinate with %d values" % len(vals))
                    pts.append((num(vals[0]), num(vals[1])))
                rings.append(pts)
            body = ""
            depth -= 1
            if multi and depth == 1 and rings:
                polys.append(rings)
                rings = []
        else:
            body += ch
    if rings:
        polys.append(rings)
    return polys


def pick_plan(named, plan):
    """The rings of the plan named `plan` (None: the file's only one)."""
    if plan is None:
        if len(named) != 1:
            raise Refuted("the file holds %d plans and the certificate names none" % len(named))
        return named[0][1]
    found = [rings for name, rings in named if name == plan]
    if len(found) != 1:
        raise Refuted("the file holds %s plan named %r" % ("no" if not found else "more than one", plan))
    return found[0]


def read_wkt(text, plan=None, name_field=None):
    t = text.strip()
    if t.upper().startswith("SRID="):
        t = t[t.index(";") + 1:]
    m = re.match(r"\s*(MULTI)?POLYGON\s*(ZM|Z|M)?\s*\(", t, re.I)
    if not m:
        raise Refuted("not a WKT POLYGON")
    dims = {None: 2, "Z": 3, "M": 3, "ZM": 4}[m.group(2).upper() if m.group(2) else None]
    polys = wkt_polygons(t, dims)
    # A MULTIPOLYGON's parts are the plans 1, 2, ... (one part: the polygon itself).
    named = [("" if len(polys) == 1 else str(k + 1), p) for k, p in enumerate(polys)]
    rings = pick_plan(named, plan)
    return rings[0], rings[1:]


def read_geojson(text, plan=None, name_field=None):
    doc = json.loads(text, parse_float=F, parse_int=F)
    named = []

    def text_of(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, F):
            return str(v.numerator) if v.denominator == 1 else None
        return v if isinstance(v, str) else None

    def rings_of(coords):
        return [[(F(p[0]), F(p[1])) for p in ring] for ring in coords]

    def geometry(g, name):
        if g["type"] == "Polygon":
            named.append((name, rings_of(g["coordinates"])))
        elif g["type"] == "MultiPolygon":
            parts = g["coordinates"]
            for k, part in enumerate(parts):
                named.append((name if len(parts) == 1 else (name + "." if name else "") + str(k + 1), rings_of(part)))
        else:
            raise Refuted("a GeoJSON %s, not a Polygon" % g["type"])

    def feature(f, index, in_collection):
        if name_field:
            name = text_of((f.get("properties") or {}).get(name_field))
        elif f.get("id") is not None and text_of(f["id"]):
            name = text_of(f["id"])
        else:
            name = str(index) if in_collection else ""
        geometry(f["geometry"], name)

    if doc.get("type") == "FeatureCollection":
        feats = doc["features"]
        for i, f in enumerate(feats):
            feature(f, i, len(feats) > 1)
    elif doc.get("type") == "Feature":
        feature(doc, 0, False)
    else:
        geometry(doc, "")
    rings = pick_plan(named, plan)
    return rings[0], rings[1:]


def read_csv(text):
    rings = []
    for line in text.splitlines():
        if line.strip():
            v = [num(x) for x in line.split(",") if x.strip()]
            rings.append([(v[2 * i], -v[2 * i + 1]) for i in range(len(v) // 2)])
    return rings[0], rings[1:]


def read_graphml(text):
    root = ET.fromstring(text)
    ns = re.match(r"\{.*\}", root.tag)
    ns = ns.group(0) if ns else ""
    keys = {k.get("id"): k.get("attr.name") for k in root.iter(ns + "key")}
    xy = {}
    for node in root.iter(ns + "node"):
        d = {keys.get(e.get("key")): e.text for e in node.iter(ns + "data")}
        xy[node.get("id")] = (num(d["vertex-coordinate-x"]), num(d["vertex-coordinate-y"]))
    adj = {v: [] for v in xy}
    for e in root.iter(ns + "edge"):
        adj[e.get("source")].append(e.get("target"))
        adj[e.get("target")].append(e.get("source"))
    seen, rings = set(), []
    for start in xy:
        if start in seen:
            continue
        ring, prev, cur = [], None, start
        while True:
            seen.add(cur)
            ring.append(xy[cur])
            nxt = [w for w in adj[cur] if w != prev]
            if not nxt or nxt[0] == start:
                break
            prev, cur = cur, nxt[0]
        rings.append(ring)
    rings.sort(key=lambda r: -abs(area2(r)))
    return rings[0], rings[1:]


def read_plan(path, fmt, plan=None, name_field=None):
    raw = open(path, "rb").read()
    digest = hashlib.sha256(raw).hexdigest()
    if fmt == "gdal":
        return digest, None, None  # a GIS source (GeoPackage, DXF, ...): not read here
    if path.endswith(".xz"):
        raw = lzma.decompress(raw)
    text = raw.decode("utf-8")
    if text.startswith("\ufeff"):
        text = text[1:]
    if fmt in ("wkt", "geojson"):
        outer, holes = {"wkt": read_wkt, "geojson": read_geojson}[fmt](text, plan, name_field)
    else:
        if plan is not None:
            raise Refuted("a %s file holds one plan; the certificate names plan %r" % (fmt, plan))
        outer, holes = {"pol": read_counted, "poly": read_counted, "csv": read_csv, "graphml": read_graphml}[fmt](text)
    return digest, outer, holes


# ---------------------------------------------------------------------------------------------
# Exact predicates
# ---------------------------------------------------------------------------------------------


def P(pair):
    return (F(pair[0]), F(pair[1]))


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def orient(a, b, c):
    d = cross(sub(b, a), sub(c, a))
    return (d > 0) - (d < 0)


def area2(ring):
    return sum(cross(ring[i], ring[(i + 1) % len(ring)]) for i in range(len(ring)))


def on_segment(p, a, b):
    return orient(a, b, p) == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and \
        min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def segments_meet(a, b, c, d):
    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return on_segment(c, a, b) or on_segment(d, a, b) or on_segment(a, c, d) or on_segment(b, c, d)


def locate(p, ring):
    """1 inside, 0 on the boundary, -1 outside (a closed, possibly weakly simple ring)."""
    n = len(ring)
    inside = False
    for i in range(n):
        a, b = ring[i], ring[(i + 1) % n]
        if on_segment(p, a, b):
            return 0
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                inside = not inside
    return 1 if inside else -1


def segment_in_sides(p, q, sides, where):
    """The closed segment pq lies in the closed region bounded by `sides` (pairs of points; the
    sides near pq are enough), `where` locating a point in it (1 in, 0 on, -1 out): no proper
    crossing, and every ring vertex on pq and every midpoint between them located inside or on."""
    if p == q:
        return where(p) >= 0
    d = sub(q, p)
    dd = dot(d, d)
    ts = {F(0), F(1)}
    for a, b in sides:
        o1, o2, o3, o4 = orient(p, q, a), orient(p, q, b), orient(a, b, p), orient(a, b, q)
        if o1 * o2 < 0 and o3 * o4 < 0:
            return False  # a proper crossing
        for x in (a, b):
            if on_segment(x, p, q):
                ts.add(dot(sub(x, p), d) / dd)
    ts = sorted(ts)
    points = [(p[0] + t * d[0], p[1] + t * d[1]) for t in ts]
    points += [(p[0] + (t0 + t1) / 2 * d[0], p[1] + (t0 + t1) / 2 * d[1]) for t0, t1 in zip(ts, ts[1:])]
    return all(where(x) >= 0 for x in points)


def segment_in(p, q, ring):
    """The closed segment pq lies in the closed polygon `ring`."""
    n = len(ring)
    return segment_in_sides(p, q, [(ring[i], ring[(i + 1) % n]) for i in range(n)], lambda x: locate(x, ring))


def hull(points):
    pts = sorted(set(points))
    if len(pts) <= 2:
        return pts
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and orient(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and orient(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def in_hull(p, h):
    if len(h) == 1:
        return p == h[0]
    if len(h) == 2:
        return on_segment(p, h[0], h[1])
    return all(orient(h[i], h[(i + 1) % len(h)], p) >= 0 for i in range(len(h)))


def clip(subject, convex):
    """Sutherland-Hodgman: `subject` clipped by the counter-clockwise convex polygon `convex`."""
    out = list(subject)
    for i in range(len(convex)):
        a, b = convex[i], convex[(i + 1) % len(convex)]
        inp, out = out, []
        if not inp:
            break
        for j in range(len(inp)):
            p, q = inp[j - 1], inp[j]
            sp, sq = cross(sub(b, a), sub(p, a)), cross(sub(b, a), sub(q, a))
            if sq >= 0:
                if sp < 0:
                    t = sp / (sp - sq)
                    out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
                out.append(q)
            elif sp >= 0:
                t = sp / (sp - sq)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def ccw(tri):
    return tri if area2(tri) > 0 else [tri[0], tri[2], tri[1]]


def overlap_area2(ring, tri):
    """Twice the area where `ring` and the triangle `tri` overlap."""
    c = clip(ring, ccw(tri))
    return abs(area2(c)) if len(c) >= 3 else F(0)


def sq_point_segment(p, a, b):
    d = sub(b, a)
    dd = dot(d, d)
    if dd == 0:
        return dot(sub(p, a), sub(p, a))
    t = min(F(1), max(F(0), dot(sub(p, a), d) / dd))
    x = (a[0] + t * d[0] - p[0], a[1] + t * d[1] - p[1])
    return dot(x, x)


def sq_segments(a, b, c, d):
    if segments_meet(a, b, c, d):
        return F(0)
    return min(sq_point_segment(a, c, d), sq_point_segment(b, c, d), sq_point_segment(c, a, b),
               sq_point_segment(d, a, b))


def clip_halfplane(poly, p, q, side):
    """The convex polygon `poly` cut to the closed half-plane side * cross(q - p, x - p) >= 0 (exact)."""
    def f(x):
        return side * cross(sub(q, p), sub(x, p))
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        fa, fb = f(a), f(b)
        if fa >= 0:
            out.append(a)
        if (fa > 0 and fb < 0) or (fa < 0 and fb > 0):
            t = fa / (fa - fb)
            out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    dedup = []
    for x in out:
        if not dedup or dedup[-1] != x:
            dedup.append(x)
    while len(dedup) > 1 and dedup[0] == dedup[-1]:
        dedup.pop()
    return dedup


def sq_polygon_segment(poly, a, b):
    """The squared distance from the closed convex polygon (possibly a segment or a point) to the
    segment ab; None for an empty polygon."""
    if not poly:
        return None
    if len(poly) == 1:
        return sq_point_segment(poly[0], a, b)
    if len(poly) == 2:
        return sq_segments(poly[0], poly[1], a, b)
    if area2(poly) != 0 and (locate(a, poly) >= 0 or locate(b, poly) >= 0):
        return F(0)
    return min(sq_segments(poly[i], poly[(i + 1) % len(poly)], a, b) for i in range(len(poly)))


PREC = 1 << 100


def sqrt_bounds(q):
    """Rationals lo <= sqrt(q) <= hi, hi - lo <= 2^-100 hi (q >= 0)."""
    if q == 0:
        return F(0), F(0)
    n, d = math.isqrt(q.numerator), math.isqrt(q.denominator)
    if n * n == q.numerator and d * d == q.denominator:
        return F(n, d), F(n, d)  # a rational root: exact
    k = 0
    while q * 4 ** k < PREC * PREC:
        k += 1
    scaled = q * 4 ** k
    s = math.isqrt(scaled.numerator // scaled.denominator)
    return F(s, 2 ** k), F(s + 1, 2 ** k)


# ---------------------------------------------------------------------------------------------
# The checks (docs/proof.md)
# ---------------------------------------------------------------------------------------------


class Counts:
    def __init__(self):
        self.cells = self.mobile = self.leaves = self.guard_sets = self.hull_sides = self.spokes = self.patrols = 0
        self.separations = 0


def simple_ring(ring, what):
    """Counter-clockwise, positive area, and no two non-adjacent sides meet (sides bucketed on a
    grid, so that only sides in one bucket are compared: about linear for a floor plan)."""
    n = len(ring)
    if n < 3 or area2(ring) <= 0:
        raise Refuted(what + ": not a counter-clockwise ring of positive area")
    xs, ys = [p[0] for p in ring], [p[1] for p in ring]
    x0, y0 = min(xs), min(ys)
    size = max(max(xs) - x0, max(ys) - y0) / max(1, math.isqrt(n)) or F(1)
    buckets = {}
    for i in range(n):
        a, b = ring[i], ring[(i + 1) % n]
        for gx in range(int((min(a[0], b[0]) - x0) / size), int((max(a[0], b[0]) - x0) / size) + 1):
            for gy in range(int((min(a[1], b[1]) - y0) / size), int((max(a[1], b[1]) - y0) / size) + 1):
                buckets.setdefault((gx, gy), []).append(i)
    done = set()
    for sides in buckets.values():
        for x in range(len(sides)):
            for y in range(x + 1, len(sides)):
                i, j = sides[x], sides[y]
                if j == (i + 1) % n or i == (j + 1) % n or (i, j) in done:
                    continue
                done.add((i, j))
                if segments_meet(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]):
                    raise Refuted(what + ": not simple (sides %d and %d meet)" % (i, j))


def check_static(cell, ring, counts):
    g = P(cell["guard"])
    if locate(g, ring) < 0:
        raise Refuted("the guard lies outside the cell")
    for i in range(len(ring)):
        if orient(ring[i], ring[(i + 1) % len(ring)], g) < 0:
            raise Refuted("the guard is outside side %d's half-plane: it does not see the whole cell" % i)
    counts.hull_sides += len(ring)


def pocket_of(ring, corner, end, hub):
    """The part of the cell the chord corner-end cuts off from the hub, as a ring."""
    n = len(ring)
    c = ring.index(corner)
    best = None
    for step in (1, -1):
        chain, i = [corner], c
        for _ in range(n):
            a, b = ring[i], ring[(i + step) % n]
            if on_segment(end, a, b) and end != a:
                if end != b:
                    chain.append(end)
                else:
                    chain.append(b)
                break
            i = (i + step) % n
            chain.append(ring[i])
        else:
            continue
        cand = chain if area2(chain) > 0 else chain[::-1]
        if len(cand) >= 3 and locate(hub, cand) < 0:
            best = cand
    return best


def same_cycle(a, b):
    if len(a) != len(b):
        return False
    if not a:
        return True
    for seq in (b, b[::-1]):
        if a[0] in seq:
            k = seq.index(a[0])
            if seq[k:] + seq[:k] == a:
                return True
    return False


def check_mobile(cell, ring, system_speed, counts):
    hub = P(cell["hub"])
    if locate(hub, ring) < 0:
        raise Refuted("the hub lies outside the cell")
    V = F(cell["speed_ratio"])
    if V > system_speed:
        raise Refuted("the cell's speed ratio is above the system's")
    spokes = []
    for j, s in enumerate(cell["spokes"]):
        path = [P(p) for p in s["path"]]
        r = F(s["radius"])
        if not r > 0:
            raise Refuted("spoke %d: radius not positive" % j)
        if path[0] != hub:
            raise Refuted("spoke %d does not start at the hub" % j)
        for a, b in zip(path, path[1:]):
            if not segment_in(a, b, ring):
                raise Refuted("spoke %d leaves the cell" % j)
        legs = [sqrt_bounds(dot(sub(b, a), sub(b, a))) for a, b in zip(path, path[1:])]
        d_hi = sum(h for _, h in legs)
        if d_hi > V * r:  # speed: d_j / r_j <= V, with d_j bounded above
            raise Refuted("spoke %d: d/r is above the claimed speed ratio %r" % (j, float(V)))
        corner = P(s["ray"][0])
        end = P(s["ray"][1])
        if corner not in ring:
            raise Refuted("spoke %d: its corner is not a vertex of the cell" % j)
        if cross(sub(corner, hub), sub(end, corner)) != 0 or dot(sub(corner, hub), sub(end, corner)) < 0:
            raise Refuted("spoke %d: the shadow ray does not continue hub -> corner" % j)
        pocket = [P(p) for p in s["pocket"]]
        if end != corner:
            if not segment_in(corner, end, ring) or locate(end, ring) != 0:
                raise Refuted("spoke %d: the shadow ray does not end on the cell's boundary" % j)
            want = pocket_of(ring, corner, end, hub)
            if want is None or not same_cycle([p for p in (pocket if area2(pocket) > 0 else pocket[::-1])], want):
                raise Refuted("spoke %d: the pocket is not the part of the cell the ray cuts off" % j)
        elif pocket and abs(area2(pocket)) > 0:
            raise Refuted("spoke %d: a zero-length ray with a pocket" % j)
        if "degenerate_ray" in s and s["degenerate_ray"] != (end == corner):
            raise Refuted("spoke %d: the ray's degenerate flag is wrong" % j)
        m = len(pocket)
        folds = m >= 3 and any(cross(sub(pocket[i], pocket[i - 1]), sub(pocket[(i + 1) % m], pocket[i])) == 0 and
                               dot(sub(pocket[i], pocket[i - 1]), sub(pocket[(i + 1) % m], pocket[i])) < 0
                               for i in range(m))
        if "pocket_folds" in s and s["pocket_folds"] != folds:
            raise Refuted("spoke %d: the pocket's fold flag is wrong" % j)
        spokes.append({"path": path, "legs": legs, "r": r, "ray": (corner, end),
                       "pocket": pocket if pocket and abs(area2(pocket)) > 0 else None, "end": path[-1]})
        counts.spokes += 1
    k = len(spokes)
    for a in range(k):  # pockets pairwise disjoint (closed)
        for b in range(a + 1, k):
            pa, pb = spokes[a]["pocket"], spokes[b]["pocket"]
            if pa and pb:
                meet = any(segments_meet(pa[i], pa[(i + 1) % len(pa)], pb[m], pb[(m + 1) % len(pb)])
                           for i in range(len(pa)) for m in range(len(pb)))
                if meet or locate(pa[0], pb) >= 0 or locate(pb[0], pa) >= 0:
                    raise Refuted("pockets %d and %d meet: the map would jump" % (a, b))
    apart2 = {(a, b): sq_segments(*spokes[a]["ray"], *spokes[b]["ray"]) for a in range(k) for b in range(a + 1, k)}
    overlapping = [(a, b) for (a, b), d2 in sorted(apart2.items()) if d2 < (spokes[a]["r"] + spokes[b]["r"]) ** 2]
    # The certificate's record of every zone pair: its exact squared distance and how it is settled.
    recorded = {tuple(z["zones"]): z for z in cell.get("zone_pairs", [])}
    if "zone_pairs" in cell and sorted(recorded) != sorted(apart2):
        raise Refuted("the zone pairs recorded are not every pair of the cell's zones")
    for (a, b), z in recorded.items():
        if F(z["squared_distance"]) != apart2[(a, b)]:
            raise Refuted("zones %d and %d: the recorded squared distance of their rays is not the exact one" % (a, b))
        if (z["settled"] == "leaf by leaf") != ((a, b) in overlapping):
            raise Refuted("zones %d and %d: recorded as %s, but the rays are %s r_a + r_b apart" %
                          (a, b, z["settled"], "less than" if (a, b) in overlapping else "at least"))
    leaves = [[P(p) for p in leaf["triangle"]] for leaf in cell["subcells"]]
    # The leaves cover the cell: each inside it, interiors pairwise disjoint, areas adding up.
    total = F(0)
    boxes = []
    for t in leaves:
        a = abs(area2(t))
        if a == 0:
            raise Refuted("a degenerate leaf")
        for i in range(3):
            if not segment_in(t[i], t[(i + 1) % 3], ring):
                raise Refuted("a leaf sticks out of the cell")
        total += a
        boxes.append((min(p[0] for p in t), min(p[1] for p in t), max(p[0] for p in t), max(p[1] for p in t)))
    if total != area2(ring):
        raise Refuted("the leaves' areas add up to %r of the cell's" % float(total / area2(ring)))
    order = sorted(range(len(leaves)), key=lambda i: boxes[i][0])
    for x, i in enumerate(order):
        for j in order[x + 1:]:
            if boxes[j][0] >= boxes[i][2]:
                break
            if boxes[j][1] >= boxes[i][3] or boxes[i][1] >= boxes[j][3]:
                continue
            if overlap_area2(leaves[i], leaves[j]) > 0:
                raise Refuted("two leaves overlap")
    for leaf, t in zip(cell["subcells"], leaves):
        groups = [[P(p) for p in g] for g in leaf["guard"]]
        check_leaf(t, groups, spokes, overlapping, hub, ring, counts, leaf)
    counts.leaves += len(leaves)


def covers_stretch(groups, path, legs, a0, a1, a0_zero, a1_end):
    """Some groups cover spoke `path` between arc lengths a0 and a1 (intervals, or exact 0 / the end)."""
    c_lo, c_hi = [F(0)], [F(0)]
    for lo, hi in legs:
        c_lo.append(c_lo[-1] + lo)
        c_hi.append(c_hi[-1] + hi)
    m = len(legs)
    for i in range(1, m + 1):
        if not a0_zero and a0[0] >= c_hi[i]:
            continue  # the stretch starts beyond this leg
        if not (a1_end and i == m) and a1[1] <= c_lo[i - 1]:
            continue  # ... or ends before it
        u, v = path[i - 1], path[i]
        s_lo = F(0) if a0_zero else max(F(0), a0[0] - c_hi[i - 1])
        e_hi = legs[i - 1][1] if a1_end and i == m else min(legs[i - 1][1], a1[1] - c_lo[i - 1])
        ok = False
        for g in groups:
            if not all(on_segment(p, u, v) for p in g):
                continue
            x = min(g, key=lambda p: dot(sub(p, u), sub(v, u)))
            y = max(g, key=lambda p: dot(sub(p, u), sub(v, u)))
            start = x == u or (not (a0_zero and i == 1) and sqrt_bounds(dot(sub(x, u), sub(x, u)))[1] <= s_lo)
            end = y == v or (not (a1_end and i == m) and sqrt_bounds(dot(sub(y, u), sub(y, u)))[0] >= e_hi)
            if start and end:
                ok = True
                break
        if not ok:
            return False
    return True


def check_tags(tags, groups, spokes, hub):
    """Each guard set is what its tag says: the hub, spoke j's end, or points of leg i of spoke j."""
    if len(tags) != len(groups):
        raise Refuted("a leaf has %d guard sets but %d tags" % (len(groups), len(tags)))
    for tag, g in zip(tags, groups):
        if tag["kind"] == "hub":
            ok = g == [hub]
        elif tag["kind"] == "spoke end":
            ok = g == [spokes[tag["spoke"]]["end"]]
        else:
            path = spokes[tag["spoke"]]["path"]
            i = tag["leg"]
            ok = (0 <= i < len(path) - 1 and all(on_segment(p, path[i], path[i + 1]) for p in g)) or \
                (len(path) == 1 and g == path)
        if not ok:
            raise Refuted("a guard set is not the %s its tag names" % tag["kind"])


def check_leaf(t, groups, spokes, overlapping, hub, ring, counts, record=None):
    if record is not None and "tags" in record:
        check_tags(record["tags"], groups, spokes, hub)
    # Visibility: the hull of the triangle and each guard set lies in the cell.
    for g in groups:
        h = hull(list(t) + g)
        for i in range(len(h)):
            if not segment_in(h[i], h[(i + 1) % len(h)], ring):
                raise Refuted("a leaf does not see all of one of its guard sets")
        counts.hull_sides += len(h)
    counts.guard_sets += len(groups)
    singles = {g[0] for g in groups if len(g) == 1}
    tri2 = abs(area2(t))
    in_pocket = False
    for j, s in enumerate(spokes):
        if s["pocket"]:
            o = overlap_area2(s["pocket"], t)
            if o > 0 and s["end"] not in singles:
                raise Refuted("a leaf reaching into pocket %d lacks the guard's stand b_%d" % (j, j))
            in_pocket = in_pocket or o == tri2
    if in_pocket:
        return
    lo2 = [sq_polygon_segment(t, *s["ray"]) for s in spokes]  # t is not degenerate (checked)
    hi2 = [max(sq_point_segment(p, *s["ray"]) for p in t) for s in spokes]
    separations = {}
    for z in (record.get("separations", []) if record is not None else []):
        separations[tuple(z["zones"])] = (P(z["line"][0]), P(z["line"][1]))
    for a, b in overlapping:  # two zones that may overlap never both reach one leaf's point
        ra2, rb2 = spokes[a]["r"] ** 2, spokes[b]["r"] ** 2
        if lo2[a] < ra2 and lo2[b] < rb2:
            # Both reach it: its recorded line must split it into a part clear of zone a (on
            # the left) and one clear of zone b (on the right), so that no point is in both.
            if (a, b) not in separations:
                raise Refuted("zones %d and %d both reach a leaf: the map may jump there" % (a, b))
            p, q = separations[(a, b)]
            if p == q:
                raise Refuted("zones %d and %d: a leaf's separating line is a point" % (a, b))
            left, right = clip_halfplane(t, p, q, 1), clip_halfplane(t, p, q, -1)
            d_left, d_right = sq_polygon_segment(left, *spokes[a]["ray"]), sq_polygon_segment(right, *spokes[b]["ray"])
            if (d_left is not None and d_left < ra2) or (d_right is not None and d_right < rb2):
                raise Refuted("zones %d and %d both reach a leaf, and its line does not keep them apart: "
                              "the map may jump there" % (a, b))
            counts.separations += 1
    zones = {z["spoke"]: z for z in record.get("zones", [])} if record is not None else {}
    for j, z in zones.items():  # the recorded distance bounds bound the exact distances
        lo, hi = F(z["delta"][0]), F(z["delta"][1])
        if lo < 0 or lo * lo > lo2[j] or hi * hi < hi2[j]:
            raise Refuted("a leaf's recorded distances from ray %d do not bound the exact ones" % j)
    whole_zone = False
    for j, s in enumerate(spokes):
        r = s["r"]
        if lo2[j] >= r * r:
            continue
        whole_zone = whole_zone or hi2[j] <= r * r
        d_lo = sum(lo for lo, _ in s["legs"])
        d_hi = sum(hi for _, hi in s["legs"])
        lo_b, hi_b = sqrt_bounds(lo2[j]), sqrt_bounds(hi2[j])
        a0_zero = hi2[j] >= r * r
        a0 = (d_lo * (1 - min(F(1), hi_b[1] / r)), d_hi * (1 - min(F(1), hi_b[0] / r)))
        a1_end = lo2[j] == 0
        a1 = (d_lo * (1 - lo_b[1] / r), d_hi * (1 - lo_b[0] / r))
        if not covers_stretch(groups, s["path"], s["legs"], a0, a1, a0_zero, a1_end):
            raise Refuted("a leaf's guard sets miss part of spoke %d's stretch d(1 - delta/r)" % j)
        if record is not None and "zones" in record:
            # The recorded arc-length range holds the exact one (rounded outward).
            if j not in zones:
                raise Refuted("zone %d reaches a leaf that does not record it" % j)
            along = (F(zones[j]["along"][0]), F(zones[j]["along"][1]))
            if along[0] > (0 if a0_zero else a0[0]) or along[1] < (d_hi if a1_end else a1[1]):
                raise Refuted("a leaf's recorded arc lengths on spoke %d do not hold the exact range" % j)
    if not whole_zone and not any(in_hull(hub, hull(g)) for g in groups):
        raise Refuted("a leaf that may lie outside every zone lacks the hub")


def check_handover(cells, polygon):
    """Cells tile the polygon along diagonals that form a tree (docs/proof.md, the whole polygon)."""
    n = len(polygon)
    sides = {}
    for c in cells:
        v = c["vertices"]
        for i in range(len(v)):
            a, b = v[i], v[(i + 1) % len(v)]
            sides[(a, b)] = sides.get((a, b), 0) + 1
    for i in range(n):
        if sides.get((i, (i + 1) % n), 0) != 1:
            raise Refuted("polygon side %d-%d is not in exactly one cell" % (i, (i + 1) % n))
    diagonals = set()
    for (a, b), m in sides.items():
        if b == (a + 1) % n:
            continue
        if m != 1 or sides.get((b, a), 0) != 1:
            raise Refuted("diagonal %d-%d is not shared by exactly two cells" % (a, b))
        diagonals.add((min(a, b), max(a, b)))
    if len(diagonals) != len(cells) - 1:
        raise Refuted("%d diagonals for %d cells: not a tree" % (len(diagonals), len(cells)))
    parent = list(range(len(cells)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    owner = {}
    for i, c in enumerate(cells):
        v = c["vertices"]
        for k in range(len(v)):
            owner.setdefault(frozenset((v[k], v[(k + 1) % len(v)])), []).append(i)
    for d in diagonals:
        a, b = owner[frozenset(d)]
        if find(a) == find(b):
            raise Refuted("the cells and diagonals have a cycle")
        parent[find(a)] = find(b)


def check_cut_ring(polygon, outer, holes):
    """With holes, `polygon` is the floor cut open: the outer ring and the holes (clockwise) joined
    by cuts, each cut a segment in the floor traversed once each way, every ring side once, the
    cuts joining every hole to the outer ring. Returns the cuts as pairs of polygon sides."""
    rings = [outer] + holes
    side_of = {}
    for k, ring in enumerate(rings):
        for i in range(len(ring)):
            side_of[(ring[i], ring[(i + 1) % len(ring)])] = k
    n = len(polygon)
    used, cut_sides = set(), {}
    for i in range(n):
        a, b = polygon[i], polygon[(i + 1) % n]
        if (a, b) in side_of and (a, b) not in used:
            used.add((a, b))
        else:
            cut_sides.setdefault(frozenset((a, b)), []).append(i)
    if len(used) != len(side_of):
        raise Refuted("the cut polygon misses sides of the floor plan's rings")
    parent = list(range(len(rings)))

    def find(x):
        while parent[x] != x:
            x = parent[x]
        return x

    ring_of = {}
    for k, ring in enumerate(rings):
        for p in ring:
            ring_of[p] = k
    cuts = []
    for key, sides in cut_sides.items():
        i, j = sides if len(sides) == 2 else (None, None)
        if i is None or polygon[i] != polygon[(j + 1) % n] or polygon[(i + 1) % n] != polygon[j]:
            raise Refuted("a side of the cut polygon is neither a ring side nor a cut traversed both ways")
        a, b = polygon[i], polygon[(i + 1) % n]
        if a not in ring_of or b not in ring_of:
            raise Refuted("a cut does not join two vertices of the rings")
        if not segment_in(a, b, outer) or any(not segment_avoids_hole(a, b, h) for h in holes):
            raise Refuted("a cut leaves the floor")
        ra, rb = find(ring_of[a]), find(ring_of[b])
        if ra == rb:
            raise Refuted("the cuts close a cycle of rings")
        parent[ra] = rb
        cuts.append((i, j))
    if len(cuts) != len(holes):
        raise Refuted("%d cuts for %d holes" % (len(cuts), len(holes)))
    return cuts


def segment_avoids_hole(p, q, hole):
    """The closed segment pq does not enter the hole's interior."""
    ccw_hole = hole[::-1]
    d = sub(q, p)
    dd = dot(d, d)
    ts = {F(0), F(1)}
    for i in range(len(ccw_hole)):
        a, b = ccw_hole[i], ccw_hole[(i + 1) % len(ccw_hole)]
        if orient(p, q, a) * orient(p, q, b) < 0 and orient(a, b, p) * orient(a, b, q) < 0:
            return False
        for x in (a, b):
            if on_segment(x, p, q):
                ts.add(dot(sub(x, p), d) / dd)
    ts = sorted(ts)
    for t0, t1 in zip(ts, ts[1:]):
        m = (t0 + t1) / 2
        if locate((p[0] + m * d[0], p[1] + m * d[1]), ccw_hole) > 0:
            return False
    return all(locate((p[0] + t * d[0], p[1] + t * d[1]), ccw_hole) <= 0 for t in ts)


def check_loops(cells, polygon, cuts):
    """docs/holes.md: a cell on a loop of the cell graph (diagonals and cuts as edges) holds a
    static guard. With the diagonals a tree, each cut closes the cycle of the tree path between the
    cells on its two sides."""
    n = len(polygon)
    owner = {}
    for c, cell in enumerate(cells):
        v = cell["vertices"]
        for k in range(len(v)):
            owner[(v[k], v[(k + 1) % len(v)])] = c
    adjacent = {c: [] for c in range(len(cells))}
    for (a, b), c in owner.items():
        if b != (a + 1) % n and (b, a) in owner:
            adjacent[c].append(owner[(b, a)])
    on_loop = set()
    for i, j in cuts:
        u, w = owner[(i, (i + 1) % n)], owner[(j, (j + 1) % n)]
        # the tree path from u to w
        prev, stack = {u: None}, [u]
        while stack:
            x = stack.pop()
            for y in adjacent[x]:
                if y not in prev:
                    prev[y] = x
                    stack.append(y)
        x = w
        while x is not None:
            on_loop.add(x)
            x = prev[x]
    for c in sorted(on_loop):
        if cells[c]["kind"] != "static":
            raise Refuted("cell %d lies on a loop round a hole but its guard moves" % c)
    for c, cell in enumerate(cells):
        if "on_hole_loop" in cell and cell["on_hole_loop"] != (c in on_loop):
            raise Refuted("cell %d's loop flag says %s, but it %s on a loop round a hole" %
                          (c, cell["on_hole_loop"], "lies" if c in on_loop else "does not lie"))
    return len(on_loop)


class FloorIndex:
    """The floor's sides (outer ring and holes) on a grid, so that the sight tests of a static
    cover look at the sides near a segment only: point location by a ray that meets the sides of
    one row of the grid, and crossings with the sides of the cells a segment's box covers."""

    def __init__(self, rings):
        self.sides = [(r[i], r[(i + 1) % len(r)]) for r in rings for i in range(len(r))]
        pts = [p for r in rings for p in r]
        self.x0, self.y0 = min(p[0] for p in pts), min(p[1] for p in pts)
        span = max(max(p[0] for p in pts) - self.x0, max(p[1] for p in pts) - self.y0)
        self.size = span / max(1, math.isqrt(len(self.sides))) or F(1)
        self.cells, self.rows = {}, {}
        for k, (a, b) in enumerate(self.sides):
            gx0, gx1 = self.gx(min(a[0], b[0])), self.gx(max(a[0], b[0]))
            gy0, gy1 = self.gy(min(a[1], b[1])), self.gy(max(a[1], b[1]))
            for gy in range(gy0, gy1 + 1):
                self.rows.setdefault(gy, []).append(k)
                for gx in range(gx0, gx1 + 1):
                    self.cells.setdefault((gx, gy), []).append(k)
        self.gx_lo, self.gx_hi = min(k[0] for k in self.cells), max(k[0] for k in self.cells)
        self.gy_lo, self.gy_hi = min(k[1] for k in self.cells), max(k[1] for k in self.cells)

    def gx(self, x):
        return math.floor((x - self.x0) / self.size)

    def gy(self, y):
        return math.floor((y - self.y0) / self.size)

    def near(self, p, q):
        found = set()
        # Only the grid's own cells hold sides (a segment far outside the floor costs no more).
        x0, x1 = max(self.gx(min(p[0], q[0])), self.gx_lo), min(self.gx(max(p[0], q[0])), self.gx_hi)
        y0, y1 = max(self.gy(min(p[1], q[1])), self.gy_lo), min(self.gy(max(p[1], q[1])), self.gy_hi)
        for gx in range(x0, x1 + 1):
            for gy in range(y0, y1 + 1):
                found.update(self.cells.get((gx, gy), ()))
        return [self.sides[k] for k in sorted(found)]

    def locate(self, p):
        """1 inside the floor, 0 on a side, -1 outside (or in a hole)."""
        for a, b in self.near(p, p):
            if on_segment(p, a, b):
                return 0
        inside = False
        for k in self.rows.get(self.gy(p[1]), ()):
            a, b = self.sides[k]
            if (a[1] > p[1]) != (b[1] > p[1]):
                x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
                if x > p[0]:
                    inside = not inside
        return 1 if inside else -1

    def segment_in(self, p, q):
        """The closed segment pq lies in the closed floor."""
        return segment_in_sides(p, q, self.near(p, q), self.locate)


def point_inside(ring):
    """A point strictly inside the simple ring (either orientation): the centroid of an ear."""
    r = ring if area2(ring) > 0 else ring[::-1]
    n = len(r)
    for i in range(n):
        a, b, c = r[i - 1], r[i], r[(i + 1) % n]
        if orient(a, b, c) <= 0:
            continue
        tri = [a, b, c]
        if any(locate(x, tri) >= 0 for x in r if x not in tri):
            continue
        return ((a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3)
    raise Refuted("a ring has no ear")


def convex_apart(a, b):
    """The convex counter-clockwise polygons a and b have disjoint interiors: a side of one has the
    other on its outer side (or on its line)."""
    for p, q in ((a, b), (b, a)):
        for i in range(len(p)):
            if all(orient(p[i], p[(i + 1) % len(p)], v) <= 0 for v in q):
                return True
    return False


def check_static_cover(cert, cells, outer, holes, system, counts, say):
    """docs/static_cover.md: the floor's triangles tile it (their sides, as a chain, are the rings'
    sides: each triangle counter-clockwise, each inner side once each way); in each triangle not
    held by a mobile cell the pieces are convex, lie in it, have disjoint interiors and add up to its
    area; the convex hull of each piece and its guard lies in the floor (its sides in the floor, no
    hole inside it). A mixed plan's mobile cells are proved like any mobile cell and are the union
    of their triangles. A patrol (a guard at the point of its segment ab nearest to the intruder,
    in a floor without holes) holds a piece in one of four ways: from a, where the piece lies on
    a's side of the perpendicular to ab at a (the hull of the piece and a in the floor); from b
    likewise; from every point of ab (the hull of the piece, a and b); from the foot of the
    perpendicular, where the piece's projection lies on ab (the hull of the piece and its
    projection). Returns the numbers of static guards, mobile cells and patrols."""
    sc = cert["static_cover"]
    rings = [outer] + holes
    points = [p for r in rings for p in r]
    chain = {}

    def add(a, b, w):
        key = (a, b) if a < b else (b, a)
        chain[key] = chain.get(key, 0) + (w if a < b else -w)

    tris = []
    for t in sc["triangles"]:
        tri = [points[t[0]], points[t[1]], points[t[2]]]
        if area2(tri) <= 0:
            raise Refuted("a triangle of the floor is not counter-clockwise with positive area")
        for i in range(3):
            add(tri[i], tri[(i + 1) % 3], 1)
        tris.append(tri)
    for k, r in enumerate(rings):  # the floor's boundary: the outer ring counter-clockwise, holes clockwise
        if (area2(r) > 0) != (k == 0):
            r = r[::-1]
        for i in range(len(r)):
            add(r[i], r[(i + 1) % len(r)], -1)
    if any(w != 0 for w in chain.values()):
        raise Refuted("the floor's triangles do not tile it (their sides are not the rings' sides)")
    guards = [P(g) for g in sc["guards"]]
    patrols = []
    for k, q in enumerate(sc.get("patrols", [])):
        a, b = P(q["a"]), P(q["b"])
        if holes:
            raise Refuted("patrol %d in a floor with holes" % k)
        if a == b:
            raise Refuted("patrol %d has a segment of no length" % k)
        if F(q["speed_ratio"]) < 1 or system < F(q["speed_ratio"]):
            # The projection onto a segment moves no faster than the point projected: the intruder's
            # speed, and no less when the intruder runs along ab.
            raise Refuted("patrol %d claims a speed ratio %r below 1, or above the system speed" % (k, q["speed_ratio"]))
        patrols.append((a, b))
    counts.patrols = len(patrols)
    held = {}
    for m in sc.get("mobile_cells", []):
        cell = cells[m["cell"]]
        if cell["kind"] != "mobile":
            raise Refuted("a mixed plan's mobile cell %d has a static guard" % m["cell"])
        ring = [P(p) for p in cell["ring"]]
        simple_ring(ring, "mobile cell %d" % m["cell"])
        check_mobile(cell, ring, system, counts)
        counts.mobile += 1
        counts.cells += 1
        total = F(0)
        for t in m["triangles"]:
            if t in held:
                raise Refuted("triangle %d is in two mobile cells" % t)
            held[t] = m["cell"]
            tri = tris[t]
            if not all(segment_in(tri[i], tri[(i + 1) % 3], ring) for i in range(3)):
                raise Refuted("triangle %d is not in mobile cell %d" % (t, m["cell"]))
            total += area2(tri)
        if total != area2(ring):
            raise Refuted("mobile cell %d is not the union of its triangles" % m["cell"])
        say("mobile cell %d: verified (%d triangles, speed %r)" % (m["cell"], len(m["triangles"]), cell["speed_ratio"]))
    floor = FloorIndex(rings)
    for k, (a, b) in enumerate(patrols):
        if not floor.segment_in(a, b):
            raise Refuted("patrol %d's segment leaves the floor" % k)
    inside_holes = [point_inside(h) for h in holes]
    by_triangle = {}
    for piece in sc["pieces"]:
        poly = [P(p) for p in piece["polygon"]]
        t, g = piece["triangle"], piece["guard"]
        patrol = piece.get("patrol", -1)
        if patrol >= 0:
            if patrol >= len(patrols):
                raise Refuted("a piece names patrol %d of %d" % (patrol, len(patrols)))
        elif not 0 <= g < len(guards):
            raise Refuted("a piece names guard %d of %d" % (g, len(guards)))
        if t in held:
            raise Refuted("a piece lies in triangle %d, which a mobile cell holds" % t)
        simple_ring(poly, "a piece of triangle %d" % t)
        if any(orient(poly[i - 1], poly[i], poly[(i + 1) % len(poly)]) < 0 for i in range(len(poly))):
            raise Refuted("a piece of triangle %d is not convex" % t)
        tri = tris[t]
        if any(orient(tri[i], tri[(i + 1) % 3], v) < 0 for v in poly for i in range(3)):
            raise Refuted("a piece of triangle %d leaves it" % t)
        if patrol >= 0:
            a, b = patrols[patrol]
            way = piece.get("way")
            u = (b[0] - a[0], b[1] - a[1])
            length2 = u[0] * u[0] + u[1] * u[1]
            along = [(v[0] - a[0]) * u[0] + (v[1] - a[1]) * u[1] for v in poly]
            if way == 0 and max(along) <= 0:
                extra = [a]
            elif way == 1 and min(along) >= length2:
                extra = [b]
            elif way == 2:
                extra = [a, b]
            elif way == 3 and min(along) >= 0 and max(along) <= length2:
                extra = [(a[0] + t_ / length2 * u[0], a[1] + t_ / length2 * u[1]) for t_ in (min(along), max(along))]
            else:
                raise Refuted("patrol %d's piece in triangle %d is not where it can be seen the way it says (%r)" %
                              (patrol, t, way))
            h = hull(poly + extra)
            who = "patrol %d" % patrol
        else:
            h = hull(poly + [guards[g]])
            who = "guard %d" % g
        for i in range(len(h)):
            counts.hull_sides += 1
            if not floor.segment_in(h[i], h[(i + 1) % len(h)]):
                raise Refuted("%s does not see all of its piece in triangle %d: a side of their hull "
                              "leaves the floor" % (who, t))
        if len(h) >= 3 and any(all(orient(h[i], h[(i + 1) % len(h)], x) > 0 for i in range(len(h)))
                               for x in inside_holes):
            raise Refuted("guard %d's hull with its piece in triangle %d holds a hole" % (g, t))
        by_triangle.setdefault(t, []).append(poly)
    for t, tri in enumerate(tris):
        if t in held:
            continue
        pieces = by_triangle.get(t, [])
        if sum(area2(p) for p in pieces) != area2(tri):
            raise Refuted("the pieces of triangle %d do not add up to it: part of it is seen by no guard" % t)
        for i in range(len(pieces)):
            for j in range(i + 1, len(pieces)):
                if not convex_apart(pieces[i], pieces[j]):
                    raise Refuted("two pieces of triangle %d overlap" % t)
    counts.guard_sets += len(sc["pieces"])
    say("static cover: verified (%d guards%s see %d pieces tiling %d triangles%s)" %
        (len(guards), " and %d patrols" % len(patrols) if patrols else "", len(sc["pieces"]), len(tris) - len(held),
         "; %d triangles in %d mobile cells" % (len(held), len(sc.get("mobile_cells", []))) if held else ""))
    return len(guards), len(sc.get("mobile_cells", [])), len(patrols)


def normalised(ring):
    if len(ring) >= 2 and ring[0] == ring[-1]:
        ring = ring[:-1]
    return ring


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    quiet = "--quiet" in argv
    if len(args) != 2:
        print(__doc__.strip().splitlines()[3].strip(), file=sys.stderr)
        return 2
    cert = json.load(open(args[0]))
    say = (lambda *a: None) if quiet else print
    problems, beyond = [], []
    counts = Counts()
    try:
        # /3 added a leaf's zone separations; a /2 certificate has none and reads the same.
        if cert.get("schema") not in ("guardspeed-certificate/2", "guardspeed-certificate/3"):
            raise Refuted("not a guardspeed-certificate/3 (or /2)")
        digest, outer, holes = read_plan(args[1], cert["input"]["format"], cert["input"].get("plan"),
                                         cert["input"].get("name_field"))
        if digest != cert["input"]["sha256"]:
            raise Refuted("the floor plan's SHA-256 is not the certificate's: another file")
        if outer is None:
            # Read through GDAL: the file is the certificate's (its SHA-256), its rings are taken from
            # the certificate; every other claim is checked on them.
            beyond.append("the floor plan is a GIS source read through GDAL, which this checker does not read: "
                          "its rings are the certificate's own (export the plan as GeoJSON or WKT to check "
                          "them against a file)")
            unscale = F(2) ** -cert.get("frame_exponent", 0)
            source = [cert["outer"]] + cert["holes"] if cert.get("holes") else [cert["polygon"]]
            rings = [[(P(p)[0] * unscale, P(p)[1] * unscale) for p in r] for r in source]
            outer, holes = rings[0], rings[1:]
        outer, holes = normalised(outer), [normalised(h) for h in holes]
        scale = F(2) ** cert.get("frame_exponent", 0)
        outer = [(x * scale, y * scale) for x, y in outer]
        holes = [[(x * scale, y * scale) for x, y in h] for h in holes]
        if area2(outer) < 0:
            outer = outer[::-1]
        holes = [h if area2(h) < 0 else h[::-1] for h in holes]
        polygon = [P(p) for p in cert["polygon"]]
        if cert["input"]["format"] == "graphml":
            # A graph's cycles have no first vertex and no order: compare rings as cycles, holes as a set.
            def same_rings(a, b):
                return len(a) == len(b) and all(any(same_cycle(x, y) for y in b) for x in a)
        else:
            def same_rings(a, b):
                return a == b
        if holes:
            if not same_rings([[P(p) for p in cert["outer"]]], [outer]) or \
                    not same_rings([[P(p) for p in h] for h in cert["holes"]], holes):
                raise Refuted("the certificate's rings are not the floor plan's")
            outer = [P(p) for p in cert["outer"]]  # (the same rings, in the certificate's order)
            holes = [[P(p) for p in h] for h in cert["holes"]]
            simple_ring(outer, "the outer ring")
            for h in holes:
                simple_ring(h[::-1], "a hole")
            cuts = check_cut_ring(polygon, outer, holes)
            if "hole_cuts" in cert and sorted(tuple(sorted(c)) for c in cert["hole_cuts"]) != \
                    sorted(tuple(sorted(c)) for c in cuts):
                raise Refuted("the recorded hole cuts are not the cut polygon's")
        elif not same_rings([polygon], [outer]):
            raise Refuted("the certificate's polygon is not the floor plan's")
        else:
            simple_ring(polygon, "the floor plan")
        system = F(cert["speed_ratio"])
        cells = cert["cells"]
        if cert["options"]["plan_kind"] != "cells":
            # A static cover (or a mixed plan): its guards, pieces and mobile cells; the cell plan
            # beside it is not the delivered plan.
            if "static_cover" not in cert:
                raise Refuted("a %s plan without its static cover" % cert["options"]["plan_kind"])
            rings_outer = [P(p) for p in cert["outer"]] if holes else polygon
            static, mobile, patrols = check_static_cover(cert, cells, rings_outer, holes, system, counts, say)
            if cert["guards_total"] != static + mobile + patrols:
                raise Refuted("%d guards claimed for %d static guards, %d mobile cells and %d patrols" %
                              (cert["guards_total"], static, mobile, patrols))
            if mobile + patrols == 0 and system != 0:
                raise Refuted("a static cover with a speed ratio above 0")
            say("lower bound and private witnesses: not re-checked (claims about optimality, not about "
                "the plan)")
            cells = []
        elif cert["guards_total"] != len(cells):
            raise Refuted("%d guards claimed for %d guard cells" % (cert["guards_total"], len(cells)))
        for i, cell in enumerate(cells):
            ring = [P(p) for p in cell["ring"]]
            what = "cell %d (piece %d, %s)" % (i, cell["piece"], cell["kind"])
            try:
                if [polygon[v] for v in cell["vertices"]] != ring:
                    raise Refuted("its ring is not the polygon's vertices it names")
                simple_ring(ring, "its ring")
                if cell["verdict"] != "proved":
                    raise Refuted("its own verdict is %s" % cell["verdict"])
                if cell["kind"] == "static":
                    check_static(cell, ring, counts)
                    say("%s: verified (the guard sees the whole cell)" % what)
                else:
                    before = counts.leaves
                    check_mobile(cell, ring, system, counts)
                    counts.mobile += 1
                    say("%s: verified (%d leaves, speed %r)" % (what, counts.leaves - before, cell["speed_ratio"]))
                counts.cells += 1
            except Refuted as e:
                problems.append("%s: %s" % (what, e))
                say("%s: REFUTED: %s" % (what, e))
        if cells:
            check_handover(cells, polygon)
        if holes and cells:
            loops = check_loops(cells, polygon, cuts)
            say("hand-over: verified (%d cells, a tree of %d diagonals; %d cuts, %d cells on loops round holes, "
                "all static)" % (len(cells), len(cells) - 1, len(cuts), loops))
        elif cells:
            say("hand-over: verified (%d cells, a tree of %d diagonals)" % (len(cells), len(cells) - 1))
    except Refuted as e:
        problems.append(str(e))
    except (KeyError, IndexError, TypeError, ValueError) as e:
        problems.append("malformed certificate or plan: %s" % e)
    summary = ("%d cells (%d mobile), %s%d leaves, %d guard sets, %d hull sides, %d spokes%s checked"
               % (counts.cells, counts.mobile, "%d patrols, " % counts.patrols if counts.patrols else "", counts.leaves,
                  counts.guard_sets, counts.hull_sides, counts.spokes,
                  ", %d zone separations" % counts.separations if counts.separations else ""))
    if problems:
        print("REFUTED: %s; %s" % (problems[0], summary))
        return 1
    if beyond:
        print("INCOMPLETE: every claim checked holds, but %s; %s" % ("; ".join(beyond), summary))
        return 2
    print("VERIFIED: %s" % summary)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
