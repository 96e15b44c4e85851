"""Approximate retrieval: Dataset.approx against `foon approx --format json`."""

import json

import pytest

import foon


def without_seconds(text):
    d = json.loads(text)
    d.pop("time_ms", None)
    return d


@pytest.fixture(scope="session")
def recipe_files(shared_dir):
    d = shared_dir.parent / "recipes"
    if not d.is_dir():
        pytest.skip("needs recipes beside FOON_DATA")
    return sorted(d.glob("*/*.json"))[:3]


def test_approx_of_recipe_files_equals_the_cli(shared, shared_dir, recipe_files, cli):
    assert recipe_files
    for f in recipe_files:
        a = shared.approx(recipe=f)
        r = cli("approx", "--data", shared_dir, "--recipe", f, "--format", "json")
        assert without_seconds(a.to_json()) == without_seconds(r.stdout), f
        assert a.found == (r.returncode == 0)
        assert str(a) == cli("approx", "--data", shared_dir, "--recipe", f).stdout
        assert abs(a.to_dict()["time_ms"] - a.seconds * 1000) < 0.01


def test_approx_of_an_ingredient_line_equals_the_cli(shared, shared_dir, cli):
    line = "salad: zucchini (sliced), tomato (chopped), feta cheese"
    a = shared.approx(ingredients=line)
    r = cli("approx", "--data", shared_dir, "--ingredients", line, "--format", "json")
    assert without_seconds(a.to_json()) == without_seconds(r.stdout)
    if a.found:
        assert a.to_svg() == cli("approx", "--data", shared_dir, "--ingredients", line, "--format", "svg").stdout


def test_approx_on_the_example(example, cli):
    line = "salad: tomato (chopped), cucumber"
    a = example.approx(ingredients=line)
    r = cli("approx", "--ingredients", line, "--format", "json")
    assert without_seconds(a.to_json()) == without_seconds(r.stdout)
    assert bool(a) == (r.returncode == 0)


def test_approx_needs_one_request(example):
    with pytest.raises(foon.UsageError, match="give recipe= or ingredients="):
        example.approx()
    with pytest.raises(foon.UsageError, match="give recipe= or ingredients="):
        example.approx(recipe="r.json", ingredients="salad: tomato")


def test_a_bad_ingredient_line_raises(example):
    with pytest.raises(foon.FoonError):
        example.approx(ingredients="")
