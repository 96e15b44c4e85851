"""Dataset.search: trees, "cannot be made" as a value, the goal forms.

The checks here are worked out in the test from the example's own files
(read with json) and the units' inputs and outputs, not by foon's check."""

import itertools
import json
import math
import xml.etree.ElementTree as ET

import pytest

import foon
from conftest import EXAMPLE

SALAD = {"label": "tomato salad", "states": ["mixed"],
         "ingredients": ["tomato", "cucumber", "olive oil"], "container": "bowl"}


def key(o):
    return (o.label, tuple(o.states), tuple(sorted(o.ingredients)), o.container)


def runs_in_order(units, kitchen, goal):
    """Simulates units in order from the kitchen: each unit's required inputs
    must be there when it runs; at the end the goal must be."""
    have = {key(foon.Object(**o)) for o in kitchen}
    for u in units:
        if not all(key(o) in have for o in u.required):
            return False
        have.update(key(o) for o in u.outputs)
    return key(goal) in have


def test_tree_attributes(example, example_kitchen):
    t = example.search("tomato salad")
    assert isinstance(t, foon.TaskTree) and isinstance(t, foon.Answer) and t
    assert t.algorithm == "optimal" and t.mode == "sound"
    assert t.executable and t.reachable and t.why is None
    assert len(t) == len(t.units) == 5
    assert [u.id for u in t.order] == [u.id for u in t.units]
    assert runs_in_order(t.order, example_kitchen, t.goal)
    assert math.isclose(t.probability, math.prod(u.success for u in t.units))
    assert t.cost == 5.0
    for u in t.units:
        assert isinstance(u.motion, str) and u.inputs and u.outputs
        o = u.outputs[0]
        assert isinstance(o.label, str) and isinstance(o.states, list)
        assert isinstance(o.ingredients, list) and (o.container is None or isinstance(o.container, str))
        assert u.at.startswith("<example>/foon.txt:")
        assert u.to_dict()["motion"] == u.motion
        assert u.to_foon().startswith("//\nO\t")
    assert t.to_foon().count("\nM\t") == 5
    assert "tomato salad" in str(t) and "tomato salad" in repr(t)


def test_optimal_is_minimal_by_brute_force(example, example_kitchen):
    """No fewer units of the FOON make the salad: every smaller set of
    units, each run whenever its required inputs are there (adding only, so
    the order does not matter), never reaches it."""
    t = example.search("tomato salad", "optimal")
    units = [({key(o) for o in u.required}, {key(o) for o in u.outputs}) for u in example.units]
    kitchen = {key(foon.Object(**o)) for o in example_kitchen}
    for n in range(1, len(t)):
        for subset in itertools.combinations(units, n):
            have, ran = set(kitchen), set()
            progress = True
            while progress:
                progress = False
                for i, (req, out) in enumerate(subset):
                    if i not in ran and req <= have:
                        ran.add(i)
                        have |= out
                        progress = True
            assert not (len(ran) == n and key(t.goal) in have)


def test_every_algorithm_gives_a_tree_that_runs(example, example_kitchen):
    for a in ["ids", "gbfs-success", "gbfs-inputs", "optimal", "max-success"]:
        t = example.search("lemonade", a)
        assert t.algorithm == a
        assert runs_in_order(t.order, example_kitchen, t.goal)
    assert example.search("lemonade", "ids").depth is not None


def test_max_success_is_most_probable(example, example_kitchen):
    best = example.search("tomato salad", "max-success").probability
    for a in ["ids", "gbfs-success", "gbfs-inputs", "optimal"]:
        assert example.search("tomato salad", a).probability <= best + 1e-12


def test_goal_forms(example):
    by_label = example.search("tomato salad").to_dict()
    assert example.search(SALAD).to_dict()["tree"] == by_label["tree"]
    assert example.search(foon.Object(**SALAD)).to_dict()["tree"] == by_label["tree"]
    assert example.goal("tomato salad") == foon.Object(**SALAD)
    assert hash(example.goal("tomato salad")) == hash(foon.Object(**SALAD))


def test_cannot_make_is_a_value(example, example_kitchen):
    c = example.search("pancake")
    assert isinstance(c, foon.CannotMake) and not c
    assert not c.executable and not c.reachable and c.units == []
    assert example.cannot_make("pancake")
    why = c.why
    assert why.goal.label == "pancake"
    assert why.additions == c.additions and len(why.additions) == 1
    assert len(why.derivation) == len(why.causes)
    for i, cause in enumerate(why.causes, start=1):
        for lack in cause.units:
            assert lack.cite in ("itself", "cycle", "hidden") or (isinstance(lack.cite, int) and lack.cite < i)
            assert lack.lacks in lack.unit.required
            assert cause.object in lack.unit.outputs
            assert lack.motion == lack.unit.motion
    assert why.causes[-1].object == why.goal
    assert why.blocking
    assert why.to_dict() == c.to_dict()["cannot_make"]
    assert "cannot be made" in str(why) and "cannot be made" in str(c)
    # The additions are enough: with them in the kitchen it can be made.
    more = example_kitchen + [a.to_dict() for a in why.additions]
    t = foon.load(kitchen=more).search("pancake")
    assert isinstance(t, foon.TaskTree) and runs_in_order(t.order, more, t.goal)


def test_paper_mode(shared):
    """The paper's algorithms as it defines them may return trees that do not
    run; such a tree says why and has no execution order."""
    blocked = []
    for g in shared.goals:
        t = shared.search(g, "gbfs-inputs", paper=True)
        assert t.mode == "paper"
        if isinstance(t, foon.TaskTree) and not t.executable:
            blocked.append(t)
    for t in blocked:
        assert t.order is None and t.why
        assert len(t.units) == len(t)


def test_pictures(example):
    t = example.search("tomato salad")
    svg = t.to_svg()
    assert ET.fromstring(svg).tag.endswith("svg")
    assert t._repr_svg_() == svg
    assert t.to_dot().startswith("digraph")
    c = example.search("pancake")
    assert "cannot be made" in c.to_svg()
    assert ET.fromstring(c._repr_svg_()).tag.endswith("svg")


def test_notebook_display(example):
    """IPython shows an answer as its SVG picture."""
    formatters = pytest.importorskip("IPython.core.formatters")
    data, _ = formatters.DisplayFormatter().format(example.search("lemonade"))
    assert ET.fromstring(data["image/svg+xml"]).tag.endswith("svg")
    data, _ = formatters.DisplayFormatter().format(example.draw(around="lemon"))
    assert "image/svg+xml" in data


def test_json_is_the_clis(example, cli):
    for goal in ["tomato salad", "lemonade", "pancake"]:
        for a in ["ids", "optimal", "max-success"]:
            r = cli("search", "--goal", goal, "-a", a, "--format", "json")
            ours = json.loads(example.search(goal, a).to_json())
            theirs = json.loads(r.stdout)
            ours.pop("time_ms"), theirs.pop("time_ms")
            assert ours == theirs


def test_svg_and_dot_are_the_clis(example, cli):
    t = example.search("lemonade", "ids")
    assert cli("search", "--goal", "lemonade", "-a", "ids", "--format", "dot").stdout == t.to_dot()
    assert cli("search", "--goal", "lemonade", "-a", "ids", "--format", "svg").stdout == t.to_svg()
