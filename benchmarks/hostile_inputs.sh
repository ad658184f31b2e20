#!/usr/bin/env bash
# Hostile inputs against the guardspeed CLI: each is generated in a scratch folder and solved once;
# the table gives the exit code, the first line of stderr, wall time and peak memory (GNU time).
# Usage: benchmarks/hostile_inputs.sh [build/guardspeed]   (about a minute; needs python3, xz)
set -uo pipefail
GS=${1:-build/guardspeed}
GS=$(realpath "$GS")
DATA=$(dirname "$0")/../tests/data/polygons
DATA=$(realpath "$DATA")
export DATA
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"

python3 - <<'EOF'
import math, random
# A GeoJSON Feature nested 40,000 deep.
open("deep.geojson", "w").write('{"type":"Feature","geometry":' * 40000 + '{"type":"Point"}' + '}' * 40000)
# Triangles at the ends of the exact range.
open("tiny.wkt", "w").write("POLYGON((0 0, 1e-330 0, 0 1e-330, 0 0))")
open("huge.wkt", "w").write("POLYGON((0 0, 1e200 0, 0 1e200, 0 0))")
# A hole touching the outer ring at a point.
open("touching.wkt", "w").write("POLYGON((0 0, 10 0, 10 10, 0 10), (0 2, 3 2, 3 4))")
# A GraphML coordinate with a newline in it.
open("newline.graphml", "w").write('<graphml><key id="d0" for="node" attr.name="vertex-coordinate-x"/>'
    '<key id="d1" for="node" attr.name="vertex-coordinate-y"/><graph>'
    '<node id="a"><data key="d0">e\n0</data><data key="d1">0</data></node></graph></graphml>')
# randsimple-200-1 scaled exactly by 1e-300, 1e-200, 1e-20, 1e+20 and 1e+200.
toks = open("DATA/agplib/randsimple-200-1.pol".replace("DATA", __import__("os").environ["DATA"])).read().split()
n = int(toks[0])
for name, num, den in (("scaled-1e-300.pol", 1, 10**300), ("scaled-1e-200.pol", 1, 10**200), ("scaled-1e-20.pol", 1, 10**20),
                       ("scaled-1e20.pol", 10**20, 1), ("scaled-1e200.pol", 10**200, 1)):
    out = [str(n)]
    for t in toks[1:1 + 2 * n]:
        p, q = t.split("/")
        out.append("%d/%d" % (int(p) * num, int(q) * den))
    open(name, "w").write(" ".join(out) + " \n")
# A 16-vertex polygon with one vertex far out (inside the 1e15 limit).
pts = [(math.cos(2 * math.pi * k / 16) * (10 if k % 2 else 5), math.sin(2 * math.pi * k / 16) * (10 if k % 2 else 5)) for k in range(16)]
pts[3] = (pts[3][0] * 9.99999999999999e13, pts[3][1] * 9.99999999999999e13)  # a spike out to ~1e15, still simple
open("far.wkt", "w").write("POLYGON((" + ", ".join("%r %r" % p for p in pts + [pts[0]]) + "))")
# 10^6 + 1 vertices (a star polygon), and 10^5-digit numbers.
m = 1000001
with open("million.poly", "w") as f:
    f.write(str(m))
    for k in range(m):
        r = 10 + (k % 7)
        a = 2 * math.pi * k / m
        f.write(" %.9f %.9f" % (r * math.cos(a), r * math.sin(a)))
open("digits.pol", "w").write("3 " + "1" * 100000 + "/1 0/1 1/1 0/1 0/1 1/1\n")
# 50 MB of '[' as GeoJSON; 600 MB of garbage.
open("brackets.geojson", "w").write("[" * 50_000_000)
with open("garbage.pol", "wb") as f:
    random.seed(1)
    block = bytes(random.getrandbits(8) for _ in range(1 << 20))
    for _ in range(600):
        f.write(block)
EOF
head -c 600000000 /dev/zero | tr '\0' ' ' | xz -1 -T1 > bomb.graphml.xz
mkfifo fifo.wkt

run() {  # name, then the command's arguments
  local name=$1
  shift
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "%M" -o mem.txt timeout 60 "$@" >out.txt 2>err.txt
  local rc=$?
  end=$(date +%s.%N)
  local msg
  msg=$(grep -v '^guardspeed: [a-z]* [0-9]' err.txt | head -1 | cut -c1-110)
  [ -z "$msg" ] && msg=$(grep -m1 "guards:" out.txt | sed 's/^ *//' | cut -c1-110)
  printf "| %-28s | %4s | %6.2f | %6d | %s |\n" "$name" "$rc" "$(echo "$end - $start" | bc)" \
    "$(( $(tail -1 mem.txt) / 1024 ))" "$msg"
}

echo "| input | exit | wall s | MiB | first line of stderr (or the summary's guard line) |"
echo "|---|---|---|---|---|"
run "GeoJSON nested 40,000 deep" "$GS" solve deep.geojson
run "triangle at 1e-330" "$GS" solve tiny.wkt
run "triangle at 1e+200" "$GS" solve huge.wkt
run "GraphML value with a newline" "$GS" solve newline.graphml
run "randsimple-200-1" "$GS" solve "$DATA/agplib/randsimple-200-1.pol"
run "... scaled by 1e-20" "$GS" solve scaled-1e-20.pol
run "... scaled by 1e+20" "$GS" solve scaled-1e20.pol
run "... scaled by 1e-200" "$GS" solve scaled-1e-200.pol
run "... scaled by 1e-300" "$GS" solve scaled-1e-300.pol
run "... scaled by 1e+200" "$GS" solve scaled-1e200.pol
run "a hole touching the outer ring" "$GS" solve touching.wkt
run "a spike out to 9.99e14" "$GS" solve far.wkt
run "10^6 + 1 vertices" "$GS" solve million.poly
run "10^5-digit number" "$GS" solve digits.pol
run "50 MB of [" "$GS" solve brackets.geojson
run "600 MB of garbage" "$GS" solve garbage.pol
run "xz bomb (600 MB of spaces)" "$GS" solve bomb.graphml.xz
run "/dev/zero" "$GS" solve /dev/zero --format wkt
run "a FIFO with no writer" "$GS" solve fifo.wkt
run "the input as --json" "$GS" solve "$DATA/agplib/min-8-1.pol" --json "$DATA/agplib/min-8-1.pol"
run "--json and --svg one file" "$GS" solve "$DATA/agplib/min-8-1.pol" --json same --svg same
run "--svg /dev/full" "$GS" solve "$DATA/agplib/min-8-1.pol" --svg /dev/full
run "--speed-factor nan" "$GS" simulate "$DATA/agplib/min-8-1.pol" --speed-factor nan
run "--sweep --steps -1" "$GS" simulate "$DATA/agplib/min-8-1.pol" --sweep --steps -1
