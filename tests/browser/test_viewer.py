"""The pictures in a real browser (headless Chromium through the DevTools protocol): the viewer
page loads without a console error, shows the plan, pans, zooms, shows a cell's guard, speed,
pieces and proof on a real click, keeps its scale bar true and plays the simulation back; every
SVG the tool writes keeps its text and shapes inside its viewBox and has what the issue asked
(a legend entry per drawn kind, the right counts with holes, integer guard ticks, a scale bar)."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))
from cdp import Browser, find_chromium  # noqa: E402

CLI = os.environ.get("GUARDSPEED_CLI", "build/guardspeed")
OFFICE = os.environ.get("GUARDSPEED_OFFICE", "examples/office.wkt")
ROOT = os.environ.get("GUARDSPEED_ROOT", ".")
PILLARS = os.path.join(ROOT, "tests/data/holes/pillars.wkt")

pytestmark = pytest.mark.skipif(find_chromium() is None, reason="no Chromium (Debian package chromium)")


def run(*args, ok=(0,)):
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)
    assert p.returncode in ok, p.stderr
    return p


@pytest.fixture(scope="module")
def browser():
    with Browser() as b:
        yield b


@pytest.fixture(scope="module")
def plans(tmp_path_factory):
    d = tmp_path_factory.mktemp("pictures")
    out = {}
    for name, plan, extra in [("office", OFFICE, ["--units", "m"]), ("holes", PILLARS, []),
                              ("cover", OFFICE, ["--max-speed-ratio", "0"])]:
        files = {k: d / ("%s.%s" % (name, k)) for k in ("json", "svg", "html")}
        run("solve", plan, "-q", "--json", files["json"], "--svg", files["svg"], "--html", files["html"], *extra)
        out[name] = {k: str(v) for k, v in files.items()}
        out[name]["report"] = json.load(open(files["json"]))
    out["front"] = {"svg": str(d / "front.svg")}
    run("front", OFFICE, "-q", "--svg", d / "front.svg")
    rand = os.path.join(os.environ.get("GUARDSPEED_DATA", os.path.join(ROOT, "tests/data/polygons")),
                        "agplib/randsimple-200-1.pol")
    out["front200"] = {"svg": str(d / "front200.svg")}
    run("front", rand, "-q", "--svg", d / "front200.svg")
    sim = {k: str(d / ("sim." + k)) for k in ("html", "json", "svg")}
    run("simulate", OFFICE, "-q", "--steps", 600, "--html", sim["html"], "--json", sim["json"], "--animation", sim["svg"])
    sim["run"] = json.load(open(sim["json"]))
    out["sim"] = sim
    return out


# ---------------------------------------------------------------- SVG

OUTSIDE = """(() => {
  const vb = document.documentElement.viewBox.baseVal, bad = [];
  let count = 0;
  for (const e of document.querySelectorAll('text, polygon, polyline, line, rect, circle, path')) {
    if (e.closest('clipPath')) continue;
    const b = e.getBBox(), m = e.getCTM();
    if (!m || (b.width === 0 && b.height === 0 && e.tagName !== 'text')) continue;
    const xs = [], ys = [];
    for (const [x, y] of [[b.x, b.y], [b.x + b.width, b.y], [b.x, b.y + b.height], [b.x + b.width, b.y + b.height]]) {
      xs.push(m.a * x + m.c * y + m.e); ys.push(m.b * x + m.d * y + m.f);
    }
    count++;
    if (Math.min(...xs) < vb.x - 0.5 || Math.min(...ys) < vb.y - 0.5 ||
        Math.max(...xs) > vb.x + vb.width + 0.5 || Math.max(...ys) > vb.y + vb.height + 0.5)
      bad.push(e.tagName + ' ' + (e.textContent || '').slice(0, 60));
  }
  return {count: count, bad: bad};
})()"""


@pytest.mark.parametrize("name", ["office", "holes", "cover", "front", "front200", "sim"])
def test_svg_everything_inside_the_viewbox(browser, plans, name):
    browser.open(plans[name]["svg"])
    r = browser.js(OUTSIDE)
    assert r["count"] > 5
    assert r["bad"] == [], r["bad"]
    assert browser.errors == []


def legend_texts(browser):
    return browser.js("[...document.querySelectorAll('#legend text')].map(t => t.textContent)")


def test_svg_legend_names_every_drawn_kind(browser, plans):
    browser.open(plans["office"]["svg"])
    texts = legend_texts(browser)
    drawn = browser.js("""Object.fromEntries([...document.querySelectorAll('svg > g[id]')]
        .map(g => [g.id, g.childElementCount]))""")
    needs = {"cells": "cell: pieces held by one guard", "static-guards": "static guard",
             "mobile-guards": "mobile guard's hub", "cut-diagonals": "cut diagonal", "kernels": "kernel",
             "reflex-vertices": "reflex vertex (of its piece)"}
    for group, label in needs.items():
        if drawn.get(group, 0) > 0:
            assert label in texts, (group, texts)
    assert "wall" in texts
    assert "hole" not in texts  # the office has none: no entry for what is not drawn


def scale_bar_check(browser, report, unit):
    """The bar stands for its label's length at the drawing's scale (the wall's width in px over
    its width in plan units)."""
    label = browser.js("document.querySelector('#scale-bar text').textContent")
    m = re.fullmatch(r"([0-9.e+-]+) (\S+)", label)
    assert m and m.group(2) == unit, label
    bar = browser.js("document.querySelector('#scale-bar path').getBBox().width")
    wall = browser.js("document.querySelector('#boundary polygon').getBBox().width")
    xs = [p[0] for p in report["polygon"]]
    px_per_unit = wall / (max(xs) - min(xs))
    assert abs(bar - float(m.group(1)) * px_per_unit) < 0.5, (bar, label, px_per_unit)
    assert 20 < bar <= 161


def test_svg_scale_bar_in_the_plans_units(browser, plans):
    browser.open(plans["office"]["svg"])
    scale_bar_check(browser, plans["office"]["report"], "m")
    browser.open(plans["holes"]["svg"])
    scale_bar_check(browser, plans["holes"]["report"], "units")
    browser.open(plans["cover"]["svg"])
    scale_bar_check(browser, plans["cover"]["report"], "units")


def test_svg_with_holes_counts_every_ring(browser, plans):
    report = plans["holes"]["report"]
    n, h = report["input"]["n"], report["input"]["holes"]
    browser.open(plans["holes"]["svg"])
    texts = legend_texts(browser)
    assert "n = %d in %d rings (%d holes)" % (n, h + 1, h) in texts, texts
    assert "floor((n+h)/3) = %d static guards suffice" % ((n + h) // 3) in texts, texts
    assert "hole" in texts and "cut that opens a hole" in texts
    assert browser.js("document.querySelectorAll('#boundary polygon').length") == h + 1


def test_front_plot_has_integer_guard_ticks(browser, plans):
    for name in ("front", "front200"):
        browser.open(plans[name]["svg"])
        labels = browser.js("[...document.querySelectorAll('text.guard-tick')].map(t => t.textContent)")
        assert len(labels) >= 2, labels
        assert all(re.fullmatch(r"\d+", t) for t in labels), labels
        steps = {int(b) - int(a) for a, b in zip(labels, labels[1:])}
        assert len(steps) == 1 and steps.pop() >= 1, labels


# ---------------------------------------------------------------- the viewer

def open_viewer(browser, path):
    browser.errors.clear()
    browser.open(path)
    browser.settle(0.3)
    assert browser.errors == [], browser.errors


def details(browser):
    return browser.js("""(() => { const d = document.getElementById('details');
        const h = d.querySelector('h2').textContent, rows = {};
        const dt = d.querySelectorAll('dt'), dd = d.querySelectorAll('dd');
        dt.forEach((t, i) => rows[t.textContent] = dd[i].textContent);
        return {heading: h, rows: rows}; })()""")


def click_plan_point(browser, x, y):
    sx, sy = browser.js("guardspeedViewer.toScreen(%r, %r)" % (x, y))
    browser.click(sx, sy)
    return sx, sy


def test_viewer_loads_and_shows_the_plan(browser, plans, tmp_path):
    open_viewer(browser, plans["office"]["html"])
    report = plans["office"]["report"]
    assert browser.js("document.querySelectorAll('#layer-cells polygon').length") == len(report["cells"])
    png = browser.screenshot(str(tmp_path / "office.png"))
    from PIL import Image
    img = Image.open(png).convert("RGB")
    w, h = img.size
    stage = img.crop((0, 70, w - 340, h))  # the drawing, without header and side panel
    pixels = list(stage.getdata())
    coloured = sum(1 for r, g, b in pixels if max(r, g, b) - min(r, g, b) > 30)
    dark = sum(1 for r, g, b in pixels if r + g + b < 150)
    assert coloured > 0.15 * len(pixels), coloured / len(pixels)  # cells filled
    assert dark > 0.005 * len(pixels)  # walls and guards drawn
    hues = {(r // 32, g // 32, b // 32) for r, g, b in pixels if max(r, g, b) - min(r, g, b) > 30}
    assert len(hues) >= 6


def test_viewer_click_shows_the_cells_guard_speed_pieces_and_proof(browser, plans):
    open_viewer(browser, plans["office"]["html"])
    report = plans["office"]["report"]
    static = next(c for c in report["cells"] if c["plan"] == "static" and len(c["pieces"]) > 1)
    mobile = next(c for c in report["cells"] if c["plan"] == "mobile")
    # a real click on the static guard (its kernel lies in its cell)
    click_plan_point(browser, *static["guards"][0]["position"])
    d = details(browser)
    assert d["heading"] == "Cell %d" % static["id"]
    assert d["rows"]["pieces"] == ", ".join(map(str, static["pieces"]))
    assert d["rows"]["proof"].startswith(static["verification"]["status"])
    assert "static at" in d["rows"]["guard %d" % viewer_guard_index(browser, static["id"])]
    # a click inside the mobile cell, away from its markers
    x, y = interior_point(browser, mobile["id"])
    click_plan_point(browser, x, y)
    d = details(browser)
    assert d["heading"] == "Cell %d" % mobile["id"], d
    shown = float(d["rows"]["V_g*/V_e"].split()[0])
    assert mobile["speed_ratio"] <= shown <= mobile["speed_ratio"] * (1 + 1e-5)  # rounded up, never below
    assert d["rows"]["proof"].startswith("proved")
    assert "mobile, hub at" in " ".join(d["rows"].values())
    assert browser.errors == []


def viewer_guard_index(browser, cell):
    return browser.js("guardspeedViewer.data.cells[%d].guards[0]" % cell)


def interior_point(browser, cell):
    """A point of the cell that the page itself hit-tests as that cell (found on a grid through the
    browser's own elementFromPoint, so markers on top are avoided)."""
    return browser.js("""(() => {
      const c = guardspeedViewer.data.cells[%d], xs = c.ring.map(p => p[0]), ys = c.ring.map(p => p[1]);
      const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
      for (let i = 1; i < 20; ++i) for (let j = 1; j < 20; ++j) {
        const x = x0 + (x1 - x0) * i / 20, y = y0 + (y1 - y0) * j / 20;
        const [sx, sy] = guardspeedViewer.toScreen(x, y), e = document.elementFromPoint(sx, sy);
        if (e && e.getAttribute('data-cell') === String(c.id) && e.tagName === 'polygon') return [x, y];
      }
      return null; })()""" % cell)


def test_viewer_zoom_keeps_the_point_under_the_cursor_and_pan_moves_the_view(browser, plans):
    open_viewer(browser, plans["office"]["html"])
    v0 = browser.js("guardspeedViewer.view()")
    sx, sy = browser.js("guardspeedViewer.toScreen(30, 5)")
    browser.wheel(sx, sy, -400)
    v1 = browser.js("guardspeedViewer.view()")
    assert v1["w"] < 0.7 * v0["w"]
    sx1, sy1 = browser.js("guardspeedViewer.toScreen(30, 5)")
    assert abs(sx1 - sx) < 1 and abs(sy1 - sy) < 1
    before = details(browser)
    browser.drag(400, 400, 250, 300)
    v2 = browser.js("guardspeedViewer.view()")
    upp = v1["w"] / browser.js("document.getElementById('plan').getBoundingClientRect().width")
    assert abs((v2["x"] - v1["x"]) - 150 * upp) < 2 * upp
    assert abs((v2["y"] - v1["y"]) - 100 * upp) < 2 * upp
    assert details(browser) == before  # a drag is not a click
    browser.click(*browser.js("(() => { const r = document.getElementById('zoom-fit').getBoundingClientRect(); "
                              "return [r.x + r.width / 2, r.y + r.height / 2]; })()"))
    assert abs(browser.js("guardspeedViewer.view()")["w"] - v0["w"]) < 1e-9 * v0["w"]


def test_viewer_scale_bar_is_true_at_every_zoom(browser, plans):
    open_viewer(browser, plans["office"]["html"])
    for wheel in (0, -300, -300, 500):
        if wheel:
            browser.wheel(500, 400, wheel)
        browser.settle(0.1)
        label = browser.js("document.getElementById('scale-label').textContent")
        value, unit = label.split()
        assert unit == "m"
        bar = browser.js("document.getElementById('scale-bar').getBoundingClientRect().width")
        # the bar's border box (box-sizing: border-box) spans the length
        upp = browser.js("guardspeedViewer.view().w / document.getElementById('plan').getBoundingClientRect().width")
        assert abs(bar * upp - float(value)) <= 0.5 * upp, (label, bar, upp)
        assert 20 < bar <= 141


def test_viewer_with_holes_and_a_static_cover(browser, plans):
    open_viewer(browser, plans["holes"]["html"])
    assert browser.js("document.querySelectorAll('#layer-walls .hole').length") == plans["holes"]["report"]["input"]["holes"]
    open_viewer(browser, plans["cover"]["html"])
    report = plans["cover"]["report"]
    guards = report["static_cover"]["guards"]
    assert browser.js("document.querySelectorAll('#layer-guards .guard').length") == len(guards)
    click_plan_point(browser, *guards[2]["position"])
    d = details(browser)
    assert d["heading"] == "Static guard 2"
    assert d["rows"]["proof pieces"] == str(guards[2]["pieces"])
    assert browser.errors == []


def test_viewer_plays_the_simulation_back(browser, plans):
    sim = plans["sim"]
    open_viewer(browser, sim["html"])
    data = browser.js("(() => { const s = guardspeedViewer.data.simulation; return {share: s.in_sight_share, "
                      "own: s.own_guard_share, steps: s.steps, frames: s.times.length}; })()")
    assert data["steps"] == sim["run"]["steps"]
    assert data["share"] == sim["run"]["in_sight_share"] and data["own"] == sim["run"]["own_guard_share"]
    start = browser.js("document.getElementById('intruder').getAttribute('transform')")
    play = browser.js("(() => { const r = document.getElementById('play').getBoundingClientRect(); "
                      "return [r.x + r.width / 2, r.y + r.height / 2]; })()")
    browser.click(*play)
    assert browser.js("guardspeedViewer.playing()")
    browser.settle(1.0)
    browser.click(*play)
    frame = browser.js("guardspeedViewer.frame()")
    assert frame > 5 and not browser.js("guardspeedViewer.playing()")
    moved = browser.js("document.getElementById('intruder').getAttribute('transform')")
    assert moved != start
    # the marker stands where the run put the intruder at that frame
    x, y = browser.js("guardspeedViewer.data.simulation.intruder[guardspeedViewer.frame()]")
    m = re.match(r"translate\(([^,]+),([^)]+)\)", moved)
    assert abs(float(m.group(1)) - x) < 1e-9 * 100 and abs(float(m.group(2)) + y) < 1e-9 * 100
    assert browser.js("document.getElementById('time').textContent").startswith("t = ")
    assert browser.errors == []


def test_viewer_survives_a_hostile_file_name(browser, tmp_path):
    # the path holds "</script>" (a folder "a<" with a file "script>..."): the data must not close
    # its element, the title must not become markup
    (tmp_path / "a<").mkdir()
    odd = tmp_path / "a<" / "script><b>&'x.wkt"
    shutil.copy(OFFICE, odd)
    assert "</script>" in str(odd)
    page = tmp_path / "odd.html"
    run("solve", odd, "-q", "--html", page)
    open_viewer(browser, str(page))
    assert browser.js("document.getElementById('title').textContent") == odd.name
    assert browser.js("document.title") == "guardspeed: " + odd.name


def test_viewer_needs_no_network(plans):
    for name in ("office", "holes", "cover", "sim"):
        text = open(plans[name]["html"]).read()
        assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", text)
        assert "default-src 'none'" in text  # the page's own policy refuses any fetch
