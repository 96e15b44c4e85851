"""Dataset.experiment: the rows, the table and JSON the CLI prints, pandas."""

import json
import threading

import pytest

import foon
from conftest import ALGORITHMS, ticks_inside, without_time


def test_rows(example):
    run = example.experiment()
    assert run.complete and run.algorithms == ALGORITHMS
    assert len(run) == 3 * 5 == len(run.rows) == len(list(run))
    kinds = [type(r).__name__ for r in run]
    assert kinds[:10] == ["TaskTree"] * 10 and kinds[10:] == ["CannotMake"] * 5
    assert run[-1].why.additions == run[10].why.additions
    with pytest.raises(IndexError):
        run[15]
    for r, d in zip(run, run.to_dicts()):
        assert r.algorithm == d["algorithm"] and r.goal.label == d["goal"]
        assert "tree" not in d
    assert "3 goals" in repr(run)


def test_a_goal_not_in_the_foon_is_a_row(example):
    run = foon.load(goals=[{"label": "unicorn"}, {"label": "lemonade", "states": ["mixed"],
                            "ingredients": ["lemon juice", "water", "sugar"], "container": "glass"}]).experiment()
    missing = run[0]
    assert isinstance(missing, foon.NotInFoon) and not missing and missing.units == []
    assert "unicorn" in missing.message and "unicorn" in repr(missing)
    assert missing._repr_svg_() is None
    with pytest.raises(foon.GoalError):
        missing.to_svg()
    assert missing.to_dict()["units"] is None
    assert isinstance(run[5], foon.TaskTree)


def test_same_answers_as_search(example):
    for r in example.experiment():
        assert without_time(r.to_dict()) == without_time(example.search(r.goal, r.algorithm).to_dict())


def test_progress_and_its_errors(example):
    heard = []
    example.experiment(algorithms=["ids"], progress=lambda done, goal: heard.append((done, goal)))
    assert heard == [(0, "tomato salad"), (1, "lemonade"), (2, "pancake")]

    def fail(done, goal):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        example.experiment(progress=fail)


def test_table_and_json_are_the_clis(example, cli):
    run = example.experiment()
    assert cli("experiment").stdout == run.table()
    theirs = [without_time(json.loads(line)) for line in cli("experiment", "--json").stdout.splitlines()]
    assert [without_time(json.loads(line)) for line in run.to_json().splitlines()] == theirs
    assert [without_time(d) for d in run.to_dicts()] == theirs


def test_paper_table_from_python(shared_dir, cli):
    """The paper's experiment: its goals, its three algorithms as it defines
    them, its figures beside ours; the same table as `foon experiment --paper`."""
    data = foon.load(shared_dir, goals=shared_dir / "paper_goals.json")
    run = data.experiment(algorithms=["ids", "gbfs-success", "gbfs-inputs"], paper=True)
    theirs = cli("experiment", "--data", shared_dir, "--goals", shared_dir / "paper_goals.json",
                 "-a", "ids,gbfs-success,gbfs-inputs", "--paper")
    assert run.table() == theirs.stdout
    rows = run.to_dicts()
    assert len(rows) == 7 * 3
    assert all(r["mode"] == "paper" and "paper_units" in r for r in rows)


def test_to_pandas(example):
    pandas = pytest.importorskip("pandas")
    df = example.experiment().to_pandas()
    assert isinstance(df, pandas.DataFrame)
    assert len(df) == 15 and {"goal", "algorithm", "units", "executable"} <= set(df.columns)
    assert df[df.goal == "pancake"].units.isna().all()


def test_to_pandas_without_pandas(example, monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match="pip install pandas"):
        example.experiment().to_pandas()


def test_searches_release_the_gil(shared):
    """A Python thread keeps running while a search runs in Rust: it records
    times that fall inside the call. Were the GIL held, none could."""
    assert ticks_inside(lambda: [shared.experiment(algorithms=["max-success"]) for _ in range(2)]) > 0


def test_threads_share_one_dataset(example):
    """Searches from several threads on one dataset give the same answers."""
    want = [without_time(example.search(g, "optimal").to_dict()) for g in ("tomato salad", "lemonade")]
    got = {}

    def work(i):
        got[i] = [without_time(example.search(g, "optimal").to_dict()) for g in ("tomato salad", "lemonade")]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(v == want for v in got.values())
