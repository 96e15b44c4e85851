"""examples/python/approx_dask.py maps approx over a directory of recipes with
Dask; its answers, in path order, are the CLI's, whatever the scheduler."""

import json
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

SCRIPT = ROOT / "examples" / "python" / "approx_dask.py"

pytest.importorskip("dask")


def without_time(d):
    d = dict(d)
    d.pop("time_ms", None)
    return d


@pytest.fixture(scope="module")
def recipes(shared_dir, tmp_path_factory):
    """Two recipes of each of four dish types, copied into nested folders."""
    src = shared_dir.parent / "recipes"
    if not src.is_dir():
        pytest.skip("needs recipes beside FOON_DATA")
    d = tmp_path_factory.mktemp("recipes")
    for kind in sorted(p for p in src.iterdir() if p.is_dir())[:4]:
        for f in sorted(kind.glob("*.json"))[:2]:
            (d / kind.name).mkdir(exist_ok=True)
            shutil.copy(f, d / kind.name / f.name)
    return d


@pytest.mark.parametrize("scheduler", ["threads", "processes"])
def test_the_dask_map_answers_as_the_cli_in_path_order(shared_dir, recipes, cli, tmp_path,
                                                       scheduler):
    out = tmp_path / "answers.jsonl"
    r = subprocess.run([sys.executable, SCRIPT, shared_dir, recipes, out, "--scheduler",
                        scheduler, "--partitions", "3"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    files = sorted(str(p) for p in recipes.rglob("*.json"))
    assert len(files) == 8
    assert [row["recipe"] for row in rows] == files
    for row in rows:
        c = cli("approx", "--data", shared_dir, "--recipe", row["recipe"], "--format", "json")
        assert without_time(row["answer"]) == without_time(json.loads(c.stdout)), row["recipe"]
        assert row["found"] == (c.returncode == 0)
    assert f"8 recipes, {sum(r['found'] for r in rows)} with a tree" in r.stdout
    assert not list(tmp_path.glob("*.tmp")), "the temporary file is renamed, not left"


def test_an_empty_directory_is_refused(shared_dir, tmp_path):
    r = subprocess.run([sys.executable, SCRIPT, shared_dir, tmp_path, tmp_path / "o.jsonl"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "no recipe files" in r.stderr
    assert not (tmp_path / "o.jsonl").exists()
