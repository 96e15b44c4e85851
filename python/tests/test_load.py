"""foon.load: every form the CLI reads, and in-memory lists."""

import shutil

import pytest

import foon
from conftest import EXAMPLE


def test_no_arguments_is_the_embedded_example(example):
    assert example.name == "the embedded example"
    assert [g.label for g in example.goals] == ["tomato salad", "lemonade", "pancake"]
    assert example.unit_count == len(example.units) > 0
    assert example.object_count > 0
    assert foon.Dataset.load().unit_count == example.unit_count


def test_data_directory(tmp_path):
    for f in EXAMPLE.iterdir():
        shutil.copy(f, tmp_path / ("FOON.txt" if f.name == "foon.txt" else f.name))
    d = foon.load(tmp_path)
    assert d.name == str(tmp_path)
    assert d.search("lemonade").executable
    assert foon.load(str(tmp_path)).unit_count == d.unit_count


def test_foon_file_and_list(tmp_path, example):
    d = foon.load(EXAMPLE / "foon.txt")
    assert d.unit_count == example.unit_count
    sub = tmp_path / "subgraphs"
    sub.mkdir()
    shutil.copy(EXAMPLE / "foon.txt", sub / "a.txt")
    assert foon.load(foon=sub).unit_count == example.unit_count
    assert foon.load(foon=[EXAMPLE / "foon.txt", sub]).unit_count == example.unit_count


def test_every_form_the_cli_writes(tmp_path, example, cli):
    """The FOON as JSON, ID'd text and the lab's JSON, written by `foon
    convert`, loads to the same answers."""
    want = example.search("tomato salad").to_dict()
    want.pop("time_ms")
    for form, name in [("json", "f.json"), ("ided", "f.txt"), ("lab-json", "lab.json")]:
        cli("convert", EXAMPLE / "foon.txt", "--to", form, "-o", tmp_path / name)
        d = foon.load(foon=tmp_path / name, kitchen=EXAMPLE / "kitchen.json",
                      goals=EXAMPLE / "goal_nodes.json", motions=EXAMPLE / "motion.txt",
                      utensils=EXAMPLE / "utensils.txt")
        got = d.search("tomato salad").to_dict()
        got.pop("time_ms")
        assert d.unit_count == example.unit_count, form
        assert got["tree"] == want["tree"] and got["units"] == want["units"], form


def test_in_memory_lists(example_kitchen):
    kitchen = example_kitchen + [{"label": "milk", "container": "carton"}]
    d = foon.load(kitchen=kitchen)
    assert d.search("pancake").executable
    d = foon.load(kitchen=[foon.Object(**o) for o in kitchen])
    assert d.search("pancake").executable
    d = foon.load(goals=[{"label": "lemonade", "states": ["mixed"],
                          "ingredients": ["lemon juice", "water", "sugar"], "container": "glass"}])
    assert [g.label for g in d.goals] == ["lemonade"]
    motions = {"squeeze": 0.5, "pour": 1.0, "mix": 1.0, "stir": 1.0}
    d = foon.load(motions=motions)
    assert [u.success for u in d.units if u.motion == "squeeze"] == [0.5]
    assert "chop" in d.unknown_motions


def required_by_the_rule(unit, utensils):
    """docs/retrieval.md: all inputs, except a utensil input holding exactly
    one ingredient X when the unit also has X in [that utensil] as input."""
    def skipped(o):
        return (o.label in utensils and len(o.ingredients) == 1
                and any(x.label == o.ingredients[0] and x.container == o.label for x in unit.inputs))
    return [o for o in unit.inputs if not skipped(o)]


def test_utensils_list_changes_required_inputs(example):
    utensils = [line.strip() for line in (EXAMPLE / "utensils.txt").read_text().splitlines() if line.strip()]
    bare = foon.load(utensils=[])
    mine = foon.load(utensils=utensils)
    differ = 0
    for u, b, m in zip(example.units, bare.units, mine.units):
        assert u.required == required_by_the_rule(u, utensils) == m.required
        assert b.required == b.inputs
        differ += u.required != b.required
    assert differ > 0


def test_level_one_merges_states(example):
    d = foon.load(level=1)
    assert d.object_count < example.object_count


def test_identity(example):
    fine = foon.load(identity="fine")
    assert fine.unit_count == example.unit_count
    assert fine.search("tomato salad").to_dict()["tree"] == example.search("tomato salad").to_dict()["tree"]
    with pytest.raises(foon.UsageError, match="not an identity"):
        foon.load(identity="loose")


def test_skip_bad_units(tmp_path):
    text = (EXAMPLE / "foon.txt").read_text()
    bad = tmp_path / "bad.txt"
    bad.write_text("//\nO\tthing\nX\tnot a line\nM\tdo\nO\tother\n" + text)
    with pytest.raises(foon.ParseError) as e:
        foon.load(bad)
    assert e.value.file == str(bad) and e.value.line == 3
    d = foon.load(bad, skip_bad_units=True)
    assert len(d.skipped) == 1 and d.skipped[0].startswith(f"{bad}:3:")


def test_costs_for_min_cost(example):
    with pytest.raises(foon.UsageError):
        example.search("lemonade", "min-cost")
    d = foon.load(costs={"squeeze": 5.0})
    t = d.search("lemonade", "min-cost")
    assert t.executable and t.cost is not None


def test_repr_and_version(example):
    assert "units" in repr(example)
    assert isinstance(foon.__version__, str)
    assert foon.ALGORITHMS[:5] == ["ids", "gbfs-success", "gbfs-inputs", "optimal", "max-success"]
    assert foon.Object("x").to_dict() == {"label": "x", "states": [], "ingredients": [], "container": None}
