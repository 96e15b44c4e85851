"""The kitchen's questions: Dataset.menu, meal (search with several goals),
shop and human_steps against `foon menu`, `foon search --goal A --goal B`,
`foon shop` and `foon search --human-steps M` on the same data."""

import json

import pytest

import foon

from conftest import EXAMPLE, without_time


def same_json(ours, theirs):
    """One JSON document each, equal but for the time taken."""
    return without_time(json.loads(ours)) == without_time(json.loads(theirs))


def unique_labels(data, n):
    labels = [g.label for g in data.goals]
    return [l for l in labels if labels.count(l) == 1 and not data.cannot_make(l)][:n]


@pytest.mark.parametrize("all_dishes", [False, True])
def test_menu_equals_the_cli(shared, shared_dir, cli, all_dishes):
    menu = shared.menu(all=all_dishes)
    args = ["menu", "--data", shared_dir] + (["--all"] if all_dishes else [])
    r = cli(*args, "--format", "json")
    assert len(menu.to_json().splitlines()) == len(r.stdout.splitlines())
    assert all(map(same_json, menu.to_json().splitlines(), r.stdout.splitlines()))
    assert [without_time(d) for d in menu.dishes] == [without_time(json.loads(l)) for l in r.stdout.splitlines()]
    assert str(menu) == cli(*args).stdout
    assert menu.report() == cli(*args, "--format", "report").stdout


def test_menu_of_the_example_has_its_goals(example, cli):
    menu = example.menu()
    assert len(menu) == len(example.goals)
    theirs = cli("menu", "--format", "json").stdout.splitlines()
    assert [without_time(d) for d in menu.dishes] == [without_time(json.loads(l)) for l in theirs]
    # A dish is makeable exactly when a search finds a tree for it.
    for d in menu.dishes:
        assert d["makeable"] == (not example.cannot_make(d["label"]))


@pytest.mark.parametrize("algorithm", ["optimal", "max-success"])
def test_meal_equals_the_cli(shared, shared_dir, cli, algorithm):
    a, b = unique_labels(shared, 2)
    meal = shared.search([a, b], algorithm)
    assert isinstance(meal, foon.Meal)
    r = cli("search", "--data", shared_dir, "--goal", a, "--goal", b, "-a", algorithm, "--format", "json")
    assert same_json(meal.to_json(), r.stdout)
    assert meal.made == (r.returncode == 0)
    assert str(meal) == cli("search", "--data", shared_dir, "--goal", a, "--goal", b, "-a", algorithm).stdout
    assert same_json(shared.meal([a, b], algorithm).to_json(), meal.to_json())


def test_a_list_of_one_goal_is_a_plain_search(example):
    assert same_json(example.search(["tomato salad"]).to_json(), example.search("tomato salad").to_json())


def test_meal_of_the_example_makes_both_goals_in_no_more_units(example, cli):
    meal = example.search(["tomato salad", "lemonade"])
    assert meal.made
    d = meal.to_dict()
    r = cli("search", "--goal", "tomato salad", "--goal", "lemonade", "-a", "optimal", "--format", "json")
    assert same_json(meal.to_json(), r.stdout)
    # Independently of the library's meal: one tree makes both goals, in no
    # more units than the two trees apart and no fewer than the larger.
    apart = [len(example.search(g).units) for g in ("tomato salad", "lemonade")]
    assert max(apart) <= d["units"] <= sum(apart)
    made = [(o["label"], o["states"]) for u in d["tree"] for o in u["outputs"]]
    for g in example.goals[:2]:
        assert (g.label, g.states) in made


def test_shop_equals_the_cli(shared, shared_dir, cli):
    goals = [g.label for g in shared.goals if shared.cannot_make(g)][:2] or unique_labels(shared, 2)
    args = ["shop", "--data", shared_dir]
    for g in goals:
        args += ["--goal", g]
    shop = shared.shop(goals)
    r = cli(*args, "--format", "json")
    assert same_json(shop.to_json(), r.stdout)
    assert shop.possible == (r.returncode == 0)
    assert str(shop) == cli(*args).stdout


def test_shop_for_what_the_example_cannot_make(example, example_kitchen, cli):
    cannot = [g.label for g in example.goals if example.cannot_make(g)]
    assert cannot
    shop = example.shop(cannot[0])
    assert same_json(shop.to_json(), cli("shop", "--goal", cannot[0], "--format", "json").stdout)
    assert shop.possible
    # What it buys, added to the kitchen (read with json here), makes the goal.
    buy = shop.to_dict()["buy"]
    assert buy
    richer = foon.load(kitchen=example_kitchen + buy)
    assert not richer.cannot_make(cannot[0])
    assert richer.search(cannot[0]).executable


@pytest.mark.parametrize("m,sweep", [(0, False), (2, True)])
def test_human_steps_equals_the_cli(shared, shared_dir, cli, m, sweep):
    (a,) = unique_labels(shared, 1)
    plan = shared.search(a, human_steps=m, human_sweep=sweep)
    assert isinstance(plan, foon.HumanPlan)
    args = ["search", "--data", shared_dir, "--goal", a, "--human-steps", m] + (["--human-sweep"] if sweep else [])
    r = cli(*args, "--format", "json")
    assert same_json(plan.to_json(), r.stdout)
    assert plan.made == (r.returncode == 0)
    assert str(plan) == cli(*args).stdout
    d = plan.to_dict()
    # At most m steps go to the person, and never for a worse chance.
    assert len(d["human"]) <= m
    assert d["probability"] >= d["robot_alone"]
    assert same_json(shared.human_steps(a, m, sweep=sweep).to_json(), plan.to_json())


def test_human_steps_with_rates_of_the_example(example, cli, tmp_path):
    rates = {"pour": 0.5, "mix": 0.99}
    f = tmp_path / "rates.txt"
    f.write_text("".join(f"{k}\t{v}\n" for k, v in rates.items()))
    plan = example.human_steps(["tomato salad"], 1, human_rates=rates)
    r = cli("search", "--goal", "tomato salad", "--human-steps", 1, "--human-rates", f, "--format", "json")
    assert same_json(plan.to_json(), r.stdout)
    assert same_json(example.human_steps("tomato salad", 1, human_rates=f).to_json(), plan.to_json())


def test_human_steps_refuses_another_search_or_the_paper(example):
    with pytest.raises(foon.UsageError, match=r"most likely tree \(max-success\), not optimal"):
        example.search("tomato salad", "optimal", human_steps=1)
    with pytest.raises(foon.UsageError, match="no paper mode"):
        example.search("tomato salad", paper=True, human_steps=1)
    with pytest.raises(foon.UsageError, match="need human_steps="):
        example.search("tomato salad", human_sweep=True)
    # max-success, named, is what it searches anyway.
    assert example.search("tomato salad", "max-success", human_steps=1).made


def test_an_unknown_goal_of_a_meal_raises(example):
    with pytest.raises(foon.GoalError):
        example.search(["tomato salad", "no such dish"])


def test_an_empty_goal_list_raises(example):
    with pytest.raises(foon.UsageError, match="no goal given"):
        example.search([])
