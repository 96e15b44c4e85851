"""examples/python/research.py runs, on the embedded example and on the
shared data, and draws its tree."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET

from conftest import ROOT

SCRIPT = ROOT / "examples" / "python" / "research.py"


def run(tmp_path, *args):
    env = {k: v for k, v in os.environ.items() if k != "FOON_DATA"}
    r = subprocess.run([sys.executable, SCRIPT, *map(str, args)], capture_output=True, text=True,
                       env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_on_the_example(tmp_path):
    out = run(tmp_path)
    assert "tomato salad" in out and "cannot be made; add:" in out
    assert ET.parse(tmp_path / "research-out" / "tree.svg").getroot().tag.endswith("svg")


def test_on_the_shared_data(tmp_path, shared_dir):
    out = run(tmp_path, shared_dir, tmp_path / "out")
    assert "greek salad" in out and "(units: ours/the paper's" in out
    assert (tmp_path / "out" / "tree.svg").exists()
