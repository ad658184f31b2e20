"""`guardspeed generate` (issue 24): valid plans at any size and radius, the same for a seed,
read back exactly (run by ctest)."""
import os
import subprocess

import pytest

CLI = os.environ["GUARDSPEED_CLI"]


def run(*args, ok=(0,)):
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert p.returncode in ok, p.stderr
    return p


@pytest.mark.parametrize("n,radius", [(3, 1), (10, 1e15), (5000, 1), (5000, 1e3), (20000, 1e7), (200000, 50)])
def test_star_plans_are_valid_at_any_size_and_radius(n, radius, tmp_path):
    out = tmp_path / "star.wkt"
    run("generate", "star", "--vertices", n, "--radius", radius, "--seed", 7, "-o", out)
    report = run("solve", out, "--no-verify", "--no-merge", "--report", "summary", "--json", "-", ok=(2,)).stdout
    assert '"n": %d' % n in report  # read back with every vertex
    xs = [abs(float(t.split()[0])) for t in out.read_text()[9:-3].split(", ")]
    assert max(xs) <= radius and max(xs) >= radius / 40


def test_a_seed_gives_the_same_plan_and_another_seed_another(tmp_path):
    a = run("generate", "star", "--vertices", 500, "--seed", 3).stdout
    assert a == run("generate", "star", "--vertices", 500, "--seed", 3).stdout
    assert a != run("generate", "star", "--vertices", 500, "--seed", 4).stdout


@pytest.mark.parametrize("kind", ["comb", "pillars", "corridor"])
def test_other_kinds_are_planned_and_proved(kind, tmp_path):
    out = tmp_path / (kind + ".wkt")
    run("generate", kind, "-o", out)
    run("solve", out, "-q")  # exit 0: proved


@pytest.mark.parametrize("args,message", [(["star", "--vertices", "2"], "--vertices must be between 3 and 1000000"),
                                          (["star", "--radius", "0.5"], "radius must be between 1 and 1e15"),
                                          (["hexagon"], "unknown plan kind 'hexagon'")])
def test_bad_options_are_one_line(args, message):
    p = run("generate", *args, ok=(1,))
    assert message in p.stderr and p.stderr.count("\n") == 1
