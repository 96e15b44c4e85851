"""Python gives the CLI's answers: every goal of the shared data with every
algorithm, `search --format json` against Dataset.search(...).to_json()."""

import json

import pytest

from conftest import ALGORITHMS, without_time


def test_every_goal_and_algorithm_equals_the_cli(shared, shared_dir, cli):
    assert len(shared.goals) == 25
    compared = 0
    for goal in shared.goals:
        for a in ALGORITHMS:
            ours = json.loads(shared.search(goal, a).to_json())
            r = cli("search", "--data", shared_dir, "--goal-json", json.dumps(goal.to_dict()),
                    "-a", a, "--format", "json")
            assert without_time(ours) == without_time(json.loads(r.stdout)), (goal.label, a)
            compared += 1
    assert compared == 25 * 5


@pytest.mark.parametrize("paper", [False, True])
def test_experiment_json_equals_the_cli(shared, shared_dir, cli, paper):
    run = shared.experiment(paper=paper)
    args = ["experiment", "--data", shared_dir, "--json"] + (["--paper"] if paper else [])
    theirs = [without_time(json.loads(line)) for line in cli(*args).stdout.splitlines()]
    assert [without_time(d) for d in run.to_dicts()] == theirs
