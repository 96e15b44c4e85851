"""Dataset.schedule against `foon schedule` on the same data: the same JSON
(but for the time taken), text and timeline SVG, with every option the CLI
has (agents, durations for all or one agent, an agent's motions, one tree,
human steps)."""

import json

import pytest

import foon


def untimed(text):
    d = json.loads(text)
    d.pop("seconds", None)
    return d


def test_greek_salad_on_two_arms_is_the_clis_and_proven(shared, shared_dir, cli):
    s = shared.schedule("greek salad", agents=["left-arm", "right-arm"])
    args = ["schedule", "--data", str(shared_dir), "--goal", "greek salad", "--agents", "left-arm,right-arm"]
    assert untimed(s.to_json()) == untimed(cli(*args, "--format", "json").stdout)
    d = s.to_dict()
    assert s.scheduled and d["proven"] and d["makespan"] == d["lower_bound"]
    assert s.to_svg() == cli(*args, "--format", "svg").stdout
    assert s.to_svg().count('class="slot"') == len(d["schedule"])


def test_every_option_is_the_clis(example, cli, tmp_path):
    slow = tmp_path / "slow.txt"
    slow.write_text("chop\t100\nslice\t100\n")
    motions = tmp_path / "robot-motions.txt"
    motions.write_text("pick-and-place\t0.9\nchop\t0.8\nslice\t0.8\n")
    cases = [
        (dict(agents="robot,person"), []),
        (dict(agents="robot,person", durations={"pour": 2.5}), None),
        (dict(agents="robot,person", durations={"person": str(slow)}), ["--durations", f"person={slow}"]),
        (dict(agents="robot,person", agent_motions={"robot": str(motions)}), ["--agent-motions", f"robot={motions}"]),
        (dict(agents="left-arm,right-arm", algorithm="optimal"), ["--algorithm", "optimal"]),
        (dict(agents="robot,person", human_steps=1), ["--human-steps", "1"]),
    ]
    pour = tmp_path / "pour.txt"
    pour.write_text("pour\t2.5\n")
    for kwargs, extra in cases:
        if extra is None:
            extra = ["--durations", str(pour)]
        for goal in ["tomato salad", "lemonade"]:
            s = example.schedule(goal, **kwargs)
            args = ["schedule", "--goal", goal, "--agents", kwargs["agents"], *extra]
            r = cli(*args, "--format", "json", check=False)
            assert untimed(s.to_json()) == untimed(r.stdout), (goal, kwargs)
            assert str(s) == cli(*args, check=False).stdout, (goal, kwargs)


def test_bad_options_raise_as_the_cli_refuses(example):
    with pytest.raises(foon.FoonError, match="at most 8"):
        example.schedule("lemonade", agents=[f"r{i}" for i in range(9)])
    with pytest.raises(foon.FoonError, match="twice"):
        example.schedule("lemonade", agents="robot,robot")
    with pytest.raises(foon.FoonError, match="not one of"):
        example.schedule("lemonade", durations={"cook": {"chop": 3}})
    with pytest.raises(foon.FoonError, match="drop algorithm"):
        example.schedule("lemonade", human_steps=1, algorithm="optimal")
    with pytest.raises(foon.FoonError, match="max-nodes"):
        example.schedule("lemonade", max_nodes=10**9)
