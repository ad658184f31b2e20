#!/usr/bin/env bash
# `pip install --no-build-isolation --no-index .` into a fresh virtual environment (with Debian's
# site packages: setuptools, pybind11), offline; then the installed package, imported from outside
# the source tree, must solve the office plan as the CLI does, and pickle (run by ctest as
# package.pip).
set -euo pipefail
ROOT=$1 BUILD=$2 CLI=$3
VENV="$BUILD/pip-venv"
rm -rf "$VENV" "$ROOT/build-pip"
/usr/bin/python3 -m venv --system-site-packages "$VENV"
CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2} "$VENV/bin/pip" install --no-build-isolation --no-index -q "$ROOT"
cd "$BUILD"
want=$("$CLI" solve "$ROOT/examples/office.wkt" --json - | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['guards_total'])")
got=$(env -u PYTHONPATH "$VENV/bin/python" -c "
import pickle, sys, guardspeed
assert guardspeed.__file__.startswith('$VENV'), guardspeed.__file__
assert pickle.loads(pickle.dumps(guardspeed.solve)) is guardspeed.solve
print(guardspeed.solve(sys.argv[1], threads=1)['guards_total'])" "$ROOT/examples/office.wkt")
[ "$want" = "$got" ] || { echo "pip-installed guardspeed: $got guards, the CLI: $want" >&2; exit 1; }
echo "pip install: guardspeed $("$VENV/bin/python" -c 'import guardspeed; print(guardspeed.__version__)') solves the office plan with $got guards, as the CLI does"
rm -rf "$VENV" "$ROOT/build-pip" "$ROOT"/src/python/*.egg-info
