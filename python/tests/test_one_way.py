"""One way to say each thing (issue 25): Python's defaults and goal names
are the command's (and so /api/search's: tests/one_way.rs)."""

import json

import pytest

import foon
from conftest import without_time


def test_search_defaults_to_optimal_as_the_command(shared, shared_dir, cli):
    ours = without_time(json.loads(shared.search("greek salad").to_json()))
    theirs = without_time(json.loads(cli("search", "--data", shared_dir, "--goal", "greek salad", "--json").stdout))
    assert ours == theirs
    assert ours["algorithm"] == "optimal" and ours["units"] == 25
    paper = without_time(json.loads(shared.search("greek salad", paper=True).to_json()))
    assert paper["algorithm"] == "ids" and paper["units"] == 28


def test_salad_3_picks_the_third_salad(shared, shared_dir, cli):
    ours = without_time(json.loads(shared.search("salad#3").to_json()))
    theirs = without_time(json.loads(cli("search", "--data", shared_dir, "--goal", "salad#3", "--json").stdout))
    assert ours == theirs and ours["units"] == 27
    assert shared.goal("salad#3").container == "bowl"
    with pytest.raises(foon.GoalError, match="salad#N"):
        shared.goal("salad")
    with pytest.raises(foon.GoalError, match="from 1 to 7"):
        shared.goal("salad#8")


def test_paper_experiment_runs_the_papers_goals(shared, shared_dir, cli):
    run = shared.experiment(algorithms=["ids"], paper=True)
    assert [r.goal.label for r in run] == ["whipped cream", "greek salad", "macaroni", "sweet potato",
                                           "ice", "fried rice", "enchilada"]
    assert run.goal_list == str(shared_dir / "paper_goals.json")
    assert run.table() == cli("experiment", "--data", shared_dir, "--paper", "-a", "ids").stdout
    assert len(shared.experiment(algorithms=["ids"])) == 25
