#!/usr/bin/env python3
"""Writes the docs' pictures: the viewer and the SVG for the office and for a plan with holes,
rendered by headless Chromium. Usage: screenshots.py GUARDSPEED_CLI OUT_DIR (from the repository
root; docs/ holds the committed ones)."""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from cdp import Browser  # noqa: E402

PLANS = [("office", "examples/office.wkt", ["--units", "m"]),
         ("holes", "tests/data/polygons/with_holes/gB_simple-simple_25_100v-10h_1.pol", [])]


def main():
    cli, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp, Browser(1400, 860) as b:
        for name, plan, extra in PLANS:
            html, svg = os.path.join(tmp, name + ".html"), os.path.join(tmp, name + ".svg")
            subprocess.run([cli, "simulate", plan, "-q", "--steps", "800", "--html", html, *extra], check=True)
            subprocess.run([cli, "solve", plan, "-q", "--svg", svg, *extra], check=True)
            b.open(html)
            b.settle(0.3)
            # a cell chosen: the first mobile one, else the largest, through a real click on its guard
            sx, sy = b.js("""(() => { const d = guardspeedViewer.data;
                const c = d.cells.find(c => c.kind === 'mobile') || d.cells.reduce((a, c) => c.pieces.length > a.pieces.length ? c : a);
                const g = d.guards[c.guards[0]]; return guardspeedViewer.toScreen(g.at[0], g.at[1]); })()""")
            b.click(sx, sy)
            b.js("(() => { const s = document.getElementById('frame'); s.value = Math.floor(s.max * 0.4); "
                 "s.dispatchEvent(new Event('input')); })()")
            b.settle(0.3)
            b.screenshot(os.path.join(out, "viewer_%s.png" % name))
            b.open(svg)
            b.settle(0.2)
            w, h = b.js("[document.documentElement.width.baseVal.value, document.documentElement.height.baseVal.value]")
            b.call("Emulation.setDeviceMetricsOverride", width=int(w + 1), height=int(h + 1), deviceScaleFactor=1,
                   mobile=False)
            b.screenshot(os.path.join(out, "svg_%s.png" % name), clip={"x": 0, "y": 0, "width": w, "height": h})
            b.call("Emulation.setDeviceMetricsOverride", width=1400, height=860, deviceScaleFactor=1, mobile=False)
            if b.errors:
                raise SystemExit("page errors: %s" % b.errors)
    print("wrote", ", ".join("%s/%s_%s.png" % (out, k, n) for n, _, _ in PLANS for k in ("viewer", "svg")))


if __name__ == "__main__":
    main()
