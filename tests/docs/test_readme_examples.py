"""Every printed example in the README and docs/ is true: each fenced block that starts with
`$ ./build/guardspeed ...` is run from the repository's root (with the build's binary) and must
print exactly the lines that follow it (run by ctest as docs.examples)."""
import glob
import os
import shlex
import subprocess

import pytest

ROOT = os.environ["GUARDSPEED_ROOT"]
CLI = os.environ["GUARDSPEED_CLI"]


def examples():
    found = []
    for doc in [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md"))):
        lines = open(doc).read().split("\n")
        i = 0
        while i < len(lines):
            if lines[i].startswith("```") and i + 1 < len(lines) and lines[i + 1].startswith("$ ./build/guardspeed "):
                j = i + 2
                while not lines[j].startswith("```"):
                    j += 1
                found.append(pytest.param(lines[i + 1][2:], lines[i + 2:j],
                                          id="%s:%d" % (os.path.relpath(doc, ROOT), i + 2)))
                i = j
            i += 1
    return found


def test_there_are_examples():
    assert len(examples()) >= 4


@pytest.mark.parametrize("command,expected", examples())
def test_example_prints_what_the_docs_say(command, expected):
    words = shlex.split(command)
    assert words[0] == "./build/guardspeed"
    run = subprocess.run([CLI] + words[1:], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert run.returncode in (0, 2), run.stderr
    assert run.stdout.rstrip("\n").split("\n") == expected
