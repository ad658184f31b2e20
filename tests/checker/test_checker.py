"""The independent checker (checker/guardspeed_check.py) against guardspeed's certificates: every
test plan's certificate is VERIFIED (default options and --no-merge), and tampered certificates are
REFUTED (run by ctest as checker.certificates, label slow). Plans with holes included: the
checker re-checks the cut polygon and the loops round holes too."""
import copy
import glob
import json
import math
import os
import re
import subprocess
import sys

import jsonschema  # Debian's python3-jsonschema
import pytest

CLI = os.environ["GUARDSPEED_CLI"]
DATA = os.environ["GUARDSPEED_DATA"]
OFFICE = os.environ["GUARDSPEED_OFFICE"]
CHECKER = os.environ["GUARDSPEED_CHECKER"]
SCHEMA = json.load(open(os.path.join(os.path.dirname(CHECKER), "..", "docs", "certificate.schema.json")))

PLANS = sorted(p for p in glob.glob(os.path.join(DATA, "*", "*")) if not p.endswith((".md", "LICENSE")))


def certificate(plan, tmp_path, *options):
    out = tmp_path / ("%s.cert.json" % os.path.basename(plan))
    r = subprocess.run([CLI, "verify", plan, "--certificate", str(out), "-q"] + list(options), capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    return json.load(open(out))


def check(cert, plan, tmp_path):
    path = tmp_path / "checked.json"
    path.write_text(json.dumps(cert))
    r = subprocess.run([sys.executable, CHECKER, str(path), plan, "--quiet"], capture_output=True, text=True,
                       timeout=900)
    return r.returncode, r.stdout.strip() + r.stderr.strip()


@pytest.mark.parametrize("options", [[], ["--no-merge"]], ids=["default", "no-merge"])
@pytest.mark.parametrize("plan", PLANS, ids=[os.path.basename(p) for p in PLANS])
def test_every_test_plan_is_verified(plan, options, tmp_path):
    cert = certificate(plan, tmp_path, *options)
    jsonschema.validate(cert, SCHEMA)
    rc, out = check(cert, plan, tmp_path)
    assert rc == 0 and out.startswith("VERIFIED: "), out


@pytest.fixture(scope="module")
def mobile_certificate(tmp_path_factory):
    plan = os.path.join(DATA, "agplib", "min-100-1.pol")  # 12 mobile cells
    cert = certificate(plan, tmp_path_factory.mktemp("cert"))
    cells = [i for i, c in enumerate(cert["cells"]) if c["kind"] == "mobile"]
    assert len(cells) >= 5
    return plan, cert, cells


def tampered(cert, change):
    c = copy.deepcopy(cert)
    change(c)
    return c


def first_mobile(c):
    return next(x for x in c["cells"] if x["kind"] == "mobile")


def zone_leaf(cell):
    return next(l for l in cell["subcells"] if l["region"].startswith("zone") and len(l["guard"]) >= 1)


def frac(s):
    from fractions import Fraction
    return Fraction(s)


def shift_leaf(leaf):
    x, y = leaf["triangle"][0]
    leaf["triangle"][0] = [str(frac(x) + frac("1/100")), y]


def replace_by_hub(cell):
    leaf = zone_leaf(cell)
    leaf["guard"] = [[cell["hub"]]]


def move_static(c):
    cell = next(x for x in c["cells"] if x["kind"] == "static")
    cell["guard"] = [str(frac(cell["guard"][0]) + 10 ** 6), cell["guard"][1]]


def move_hub(c):
    # The hub moves with every spoke's start, so only the geometry can refute it.
    cell = first_mobile(c)
    hub = [str(frac(cell["hub"][0]) + frac("1/1000")), cell["hub"][1]]
    cell["hub"] = hub
    for s in cell["spokes"]:
        s["path"][0] = hub


def scale_radius(c, factor):
    s = first_mobile(c)["spokes"][0]
    s["radius"] *= factor


def speed_down(c):
    cell = first_mobile(c)
    cell["speed_ratio"] = math.nextafter(cell["speed_ratio"], 0)


def first_pair(c):
    return next(x for x in c["cells"] if x["kind"] == "mobile" and x["zone_pairs"])["zone_pairs"][0]


def stretch_leaf(c):
    """A leaf of the first mobile cell with a guard set on a spoke's leg, and that set's index."""
    for cell in c["cells"]:
        for leaf in cell.get("subcells", []):
            for i, tag in enumerate(leaf["tags"]):
                if tag["kind"] == "stretch" and leaf["zones"]:
                    return leaf, i
    raise AssertionError("no stretch")


def retag(c):
    leaf, i = stretch_leaf(c)
    leaf["tags"][i] = {"kind": "hub"}


def lower_delta(c):
    leaf, _ = stretch_leaf(c)
    leaf["zones"][0]["delta"][1] /= 2


def narrow_along(c):
    leaf, _ = stretch_leaf(c)
    z = leaf["zones"][0]
    z["along"][1] = (z["along"][0] + z["along"][1]) / 2


def drop_zone(c):
    leaf, _ = stretch_leaf(c)
    leaf["zones"].pop(0)


# Each tamper and what the refusal must name.
MUTATIONS = {
    "zone pair's distance altered": (lambda c: first_pair(c).__setitem__(
        "squared_distance", str(frac(first_pair(c)["squared_distance"]) + 1)), "squared distance"),
    "zone pair's settling flipped": (lambda c: first_pair(c).__setitem__(
        "settled", "leaf by leaf" if first_pair(c)["settled"] == "apart" else "apart"), "recorded as"),
    "zone pair dropped": (lambda c: next(x for x in c["cells"] if x.get("zone_pairs"))["zone_pairs"].pop(),
                          "every pair"),
    "guard set mis-tagged": (retag, "its tag names"),
    "leaf's distance bound lowered": (lower_delta, "do not bound"),
    "leaf's arc-length range narrowed": (narrow_along, "do not hold the exact range"),
    "leaf's zone record dropped": (drop_zone, "does not record it"),
    "radius up": (lambda c: scale_radius(c, 1.5), "spoke"),
    "hub moved": (move_hub, ""),
    "leaf dropped": (lambda c: first_mobile(c)["subcells"].pop(0), "areas add up"),
    "leaf shifted": (lambda c: shift_leaf(first_mobile(c)["subcells"][0]), ""),
    "guard set replaced by the hub": (lambda c: replace_by_hub(first_mobile(c)), "spoke"),
    "claimed speed down one ulp": (speed_down, "above the claimed speed ratio"),
    "system speed below a cell's": (lambda c: c.__setitem__("speed_ratio", c["speed_ratio"] / 2), "above the system"),
    "static guard moved out": (move_static, "guard"),
    "another floor plan": (lambda c: c["input"].__setitem__("sha256", "0" * 64), "SHA-256"),
    "a cell dropped": (lambda c: c["cells"].pop(), ""),
}


@pytest.mark.parametrize("name", sorted(MUTATIONS))
def test_every_tamper_is_refused(name, mobile_certificate, tmp_path):
    plan, cert, _ = mobile_certificate
    rc, out = check(cert, plan, tmp_path)
    assert rc == 0, out  # the untouched certificate passes
    change, reason = MUTATIONS[name]
    rc, out = check(tampered(cert, change), plan, tmp_path)
    assert rc == 1 and out.startswith("REFUTED: ") and (reason in out or (name == "radius up" and "zones" in out)), (name, out)
    print(name, "->", out.split(";")[0])


@pytest.fixture(scope="module")
def separated_certificate(tmp_path_factory):
    """A plan whose proofs have leaves that two overlapping zones both reach, kept apart by a line."""
    plan = os.path.join(DATA, "agplib", "randsimple-1000-1.pol")
    cert = certificate(plan, tmp_path_factory.mktemp("cert"))
    leaves = [l for c in cert["cells"] for l in c.get("subcells", []) if l.get("separations")]
    assert leaves
    return plan, cert


def separated_leaf(c):
    return next(l for x in c["cells"] for l in x.get("subcells", []) if l.get("separations"))


def swap_line(c):
    line = separated_leaf(c)["separations"][0]["line"]
    line.reverse()


SEPARATION_TAMPERS = {
    "separation dropped": (lambda c: separated_leaf(c).pop("separations"), "both reach a leaf: the map may jump"),
    "separating line reversed": (swap_line, "does not keep them apart"),
    "separating line a point": (lambda c: separated_leaf(c)["separations"][0].__setitem__(
        "line", [separated_leaf(c)["separations"][0]["line"][0]] * 2), "is a point"),
}


def test_leaves_kept_apart_by_a_line_are_verified_and_tampers_refused(separated_certificate, tmp_path):
    plan, cert = separated_certificate
    rc, out = check(cert, plan, tmp_path)
    assert rc == 0 and "zone separations checked" in out, out
    for name, (change, reason) in sorted(SEPARATION_TAMPERS.items()):
        rc, out = check(tampered(cert, change), plan, tmp_path)
        assert rc == 1 and out.startswith("REFUTED: ") and reason in out, (name, out)


def test_a_wrong_loop_flag_is_refused(tmp_path):
    plan = os.path.join(DATA, "with_holes", "gB_simple-simple_25_100v-10h_1.pol")
    cert = certificate(plan, tmp_path)
    flags = [c["on_hole_loop"] for c in cert["cells"]]
    assert any(flags) and not all(flags)
    i = flags.index(False)
    rc, out = check(tampered(cert, lambda c: c["cells"][i].__setitem__("on_hole_loop", True)), plan, tmp_path)
    assert rc == 1 and "loop flag" in out, out


def test_a_mobile_guard_on_a_loop_round_a_hole_is_refused(tmp_path):
    plan = os.path.join(DATA, "with_holes", "gB_simple-simple_25_100v-10h_1.pol")
    cert = certificate(plan, tmp_path)
    rc, out = check(cert, plan, tmp_path)
    assert rc == 0, out
    mobile = first_mobile(cert)
    # Give a static cell on a loop the mobile cell's kind and roadmap: its proof may still hold,
    # but the hand-over round the hole would not.
    for i, cell in enumerate(cert["cells"]):
        if cell["kind"] == "static":
            bad = copy.deepcopy(cert)
            bad["cells"][i].update({k: mobile[k] for k in ("kind", "hub", "spokes", "subcells", "speed_ratio")})
            rc, out = check(bad, plan, tmp_path)
            assert rc == 1 and out.startswith("REFUTED: "), out
            break


# ---------------------------------------------------------------- static covers and mixed plans

COVERS = [(OFFICE, ["--max-speed-ratio", "0"], "static-cover"),
          (os.path.join(DATA, "agplib", "randsimple-200-1.pol"), ["--max-speed-ratio", "0"], "static-cover"),
          (os.path.join(DATA, "agplib", "randsimple-500-1.pol"), ["--plan", "fewest"], "mixed"),
          # mobile cells beyond the merged plan's: the cells formed round them
          (os.path.join(DATA, "agplib", "random-1000-1.pol"), ["--plan", "fewest"], "mixed"),
          # patrols: guards at the intruder's projection on a segment
          (os.path.join(DATA, "agplib", "random-500-1.pol"), ["--plan", "fewest"], "mixed"),
          (os.path.join(DATA, "with_holes", "gB_simple-simple_25_100v-10h_1.pol"), ["--max-speed-ratio", "0"],
           "static-cover"),
          (os.path.join(DATA, "with_holes", "general_400_1.graphml.xz"), ["--plan", "cover"], "static-cover")]


@pytest.mark.parametrize("plan,options,kind", COVERS, ids=[os.path.basename(p) + ":" + k for p, _, k in COVERS])
def test_static_covers_and_mixed_plans_are_verified(plan, options, kind, tmp_path):
    cert = certificate(plan, tmp_path, *options)
    assert cert["options"]["plan_kind"] == kind
    jsonschema.validate(cert, SCHEMA)
    rc, out = check(cert, plan, tmp_path)
    assert rc == 0 and out.startswith("VERIFIED: "), out
    if kind == "mixed":
        sc = cert["static_cover"]
        assert sc["mobile_cells"] or sc["patrols"], out
        if sc["mobile_cells"]:
            assert not re.search(r"\b0 cells", out), out
        if sc["patrols"]:
            assert re.search(r"\b%d patrols, " % len(sc["patrols"]), out), out


@pytest.fixture(scope="module")
def cover_certificates(tmp_path_factory):
    d = tmp_path_factory.mktemp("covers")
    static = certificate(OFFICE, d, "--max-speed-ratio", "0")
    mixed_plan = os.path.join(DATA, "agplib", "randsimple-500-1.pol")
    mixed = certificate(mixed_plan, d, "--plan", "fewest")
    patrol_plan = os.path.join(DATA, "agplib", "random-500-1.pol")
    patrol = certificate(patrol_plan, d, "--plan", "fewest")
    assert patrol["static_cover"]["patrols"]
    return {"static": (OFFICE, static), "mixed": (mixed_plan, mixed), "patrol": (patrol_plan, patrol)}


def _patrol_piece_way(c, old, new):
    piece = next(p for p in c["static_cover"]["pieces"] if p.get("way") == old)
    piece["way"] = new


def _patrol_end_out(c):
    """A patrol's end b moved far outside the floor."""
    q = c["static_cover"]["patrols"][0]
    q["b"] = [str(frac(q["b"][0]) + 10 ** 9), q["b"][1]]


def _far_guard(c):
    """The first guard moved to another guard's place (both points of the floor): it no longer sees its pieces."""
    g = c["static_cover"]["guards"]
    g[0] = g[len(g) // 2]


def _shift_piece(c):
    p = c["static_cover"]["pieces"][0]["polygon"]
    x, y = p[0]
    p[0] = [str(frac(x) + frac("1/1000")), str(frac(y) + frac("1/1000"))]


def _swap_piece_triangle(c):
    pieces = c["static_cover"]["pieces"]
    other = next(p for p in pieces if p["triangle"] != pieces[0]["triangle"])
    pieces[0]["triangle"] = other["triangle"]


COVER_TAMPERS = {
    "guard moved": ("static", _far_guard, "does not see"),
    "piece dropped": ("static", lambda c: c["static_cover"]["pieces"].pop(), "do not add up"),
    "piece duplicated": ("static", lambda c: c["static_cover"]["pieces"].append(c["static_cover"]["pieces"][0]),
                         "do not add up"),
    "piece corner moved": ("static", _shift_piece, "triangle"),
    "piece in another triangle": ("static", _swap_piece_triangle, "leaves it"),
    "triangle dropped": ("static", lambda c: c["static_cover"]["triangles"].pop(0), "tile"),
    "guard count lowered": ("static", lambda c: c.update(guards_total=c["guards_total"] - 1), "guards claimed"),
    "guard dropped": ("static", lambda c: c["static_cover"]["guards"].pop(), "names guard"),
    "static cover claims a speed": ("static", lambda c: c.update(speed_ratio=0.5), "speed ratio above 0"),
    "mobile cell dropped": ("mixed", lambda c: c["static_cover"]["mobile_cells"].pop(), "seen by no guard"),
    "mobile cell's triangles dropped": ("mixed", lambda c: c["static_cover"]["mobile_cells"][0]["triangles"].pop(),
                                        "not the union"),
    "mixed speed halved": ("mixed", lambda c: c.update(speed_ratio=c["speed_ratio"] / 2), "above the system"),
    "patrol piece seen from the foot claimed from a": ("patrol", lambda c: _patrol_piece_way(c, 3, 0), "patrol"),
    "patrol piece seen from a claimed from the foot": ("patrol", lambda c: _patrol_piece_way(c, 0, 3), "patrol"),
    "patrol end moved out": ("patrol", _patrol_end_out, "leaves the floor"),
    "patrol slower than the intruder": ("patrol", lambda c: c["static_cover"]["patrols"][0].update(speed_ratio=0.5),
                                        "below 1"),
    "patrol dropped": ("patrol", lambda c: c["static_cover"]["patrols"].pop(), "names patrol"),
    "patrol count lowered": ("patrol", lambda c: c.update(guards_total=c["guards_total"] - 1), "guards claimed"),
}


@pytest.mark.parametrize("name", sorted(COVER_TAMPERS))
def test_every_cover_tamper_is_refused(name, cover_certificates, tmp_path):
    which, change, words = COVER_TAMPERS[name]
    plan, cert = cover_certificates[which]
    rc, out = check(tampered(cert, change), plan, tmp_path)
    assert rc == 1 and out.startswith("REFUTED: ") and words in out, out


def test_one_plan_of_a_file_of_many_is_checked_against_that_plan(tmp_path):
    """A certificate names its plan (input.plan, input.name_field): the checker reads that plan of
    the GeoJSON or MULTIPOLYGON; naming another plan is refused; a GIS source read through GDAL is
    checked on the certificate's rings, with the file's SHA-256, and said INCOMPLETE."""
    campus = os.path.join(os.path.dirname(OFFICE), "campus.geojson")
    cert = certificate(campus, tmp_path, "--name-field", "name", "--feature", "lab")
    jsonschema.validate(cert, SCHEMA)
    assert cert["input"]["plan"] == "lab" and cert["input"]["name_field"] == "name"
    rc, out = check(cert, campus, tmp_path)
    assert rc == 0 and out.startswith("VERIFIED: "), out
    rc, out = check(tampered(cert, lambda c: c["input"].update(plan="gym")), campus, tmp_path)
    assert rc == 1 and "REFUTED" in out, out
    rc, out = check(tampered(cert, lambda c: c["input"].pop("plan")), campus, tmp_path)
    assert rc == 1 and "holds 3 plans" in out, out
    wkt = tmp_path / "two.wkt"
    wkt.write_text("MULTIPOLYGON(((0 0, 4 0, 4 4, 2 1, 0 4, 0 0)), ((10 0, 14 0, 12 3, 10 0)))")
    cert = certificate(str(wkt), tmp_path, "--feature", "2")
    rc, out = check(cert, str(wkt), tmp_path)
    assert rc == 0 and out.startswith("VERIFIED: "), out
    if os.environ.get("GUARDSPEED_HAVE_GDAL") != "0" and \
            subprocess.run(["sh", "-c", "command -v ogr2ogr"], capture_output=True).returncode == 0:
        gpkg = tmp_path / "campus.gpkg"
        subprocess.run(["ogr2ogr", "-f", "GPKG", str(gpkg), campus], check=True)
        cert = certificate(str(gpkg), tmp_path, "--name-field", "name", "--feature", "lab")
        jsonschema.validate(cert, SCHEMA)
        rc, out = check(cert, str(gpkg), tmp_path)
        assert rc == 2 and out.startswith("INCOMPLETE: ") and "read through GDAL" in out, out
        rc, out = check(tampered(cert, lambda c: c["cells"][0].update(guard=c["cells"][1]["guard"])), str(gpkg),
                        tmp_path)
        assert rc == 1 and "REFUTED" in out, out
        rc, out = check(cert, campus, tmp_path)  # another file
        assert rc == 1 and "SHA-256" in out, out
