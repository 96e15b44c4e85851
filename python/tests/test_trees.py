"""Trees written elsewhere: Dataset.check_tree, repair_tree and consolidate
against `foon check --tree` and `foon consolidate` on the same files."""

import json

import pytest

import foon

from conftest import EXAMPLE, ticks_inside


@pytest.fixture(scope="session")
def generated(shared_dir):
    d = shared_dir.parent / "generated_trees"
    if not d.is_dir():
        pytest.skip("needs generated_trees beside FOON_DATA")
    return d


def candidate_files(generated, n):
    return sorted(generated.glob("1/*.json"))[:n]


def test_check_tree_equals_the_cli(shared, shared_dir, generated, cli):
    files = candidate_files(generated, 4)
    assert files
    for f in files:
        report = shared.check_tree(f)
        r = cli("check", "--data", shared_dir, "--tree", f, "--format", "json")
        assert report.to_json() == r.stdout.rstrip("\n"), f
        theirs = json.loads(r.stdout)
        assert report.sound == theirs["sound"] and report.sound == (r.returncode == 0)
        assert report.executable == theirs["executable"]
        assert report.faults == theirs["faults"]
        assert [o.to_dict() for o in report.at_hand] == theirs["at_hand"]


def test_check_tree_with_a_kitchen_equals_the_cli(shared, shared_dir, generated, cli):
    f = candidate_files(generated, 1)[0]
    kitchen = shared_dir / "kitchen.json"
    report = shared.check_tree(f, kitchen=kitchen)
    r = cli("check", "--data", shared_dir, "--kitchen", kitchen, "--tree", f, "--format", "json")
    assert report.to_json() == r.stdout.rstrip("\n")
    assert str(report) == cli("check", "--data", shared_dir, "--kitchen", kitchen, "--tree", f).stdout


def test_repair_tree_equals_the_cli(shared, shared_dir, generated, cli, tmp_path):
    for f in candidate_files(generated, 3):
        ours, theirs = tmp_path / ("py-" + f.name), tmp_path / ("cli-" + f.name)
        repaired = shared.repair_tree(f, ours)
        r = cli("check", "--data", shared_dir, "--tree", f, "--repair", "-o", theirs, "--format", "json")
        # The JSON names the file written; the rest is the same.
        assert repaired.to_json() == r.stdout.rstrip("\n").replace(str(theirs), str(ours))
        assert ours.read_bytes() == theirs.read_bytes()
        assert repaired.sound == (r.returncode == 0)


@pytest.mark.parametrize("repair", [False, True])
def test_consolidate_a_folder_equals_the_cli(shared, shared_dir, generated, cli, repair):
    costs = generated / "motion_cost.json"
    c = shared.consolidate(generated, costs=costs, repair=repair)
    args = ["consolidate", generated, "--data", shared_dir, "--costs", costs, "--format", "json"]
    r = cli(*args + (["--repair"] if repair else []))
    lines = r.stdout.splitlines()
    assert c.to_json() == "\n".join(lines)
    assert c.rows == [json.loads(line) for line in lines[:-1]]
    assert c.totals == json.loads(lines[-1])
    assert len(c) == len({p.stem for p in generated.glob("*/*.json")})
    assert c.all_made == (r.returncode == 0)


def test_consolidate_files_of_one_recipe_equals_the_cli(shared, shared_dir, generated, cli):
    stem = candidate_files(generated, 1)[0].name
    files = sorted(generated.glob(f"*/{stem}"))
    assert len(files) > 1
    c = shared.consolidate(files, algorithm="optimal")
    r = cli("consolidate", *files, "--data", shared_dir, "-a", "optimal")
    assert str(c) == r.stdout
    assert [row["recipe"] for row in c.rows] == [files[0].stem]


def test_a_tree_the_example_retrieves_checks_sound(example, tmp_path):
    # The optimal tree, written as FOON text, runs from the kitchen it came from.
    tree = example.search("tomato salad")
    path = tmp_path / "salad.txt"
    path.write_text(tree.to_foon())
    report = example.check_tree(path, kitchen=example_kitchen_path())
    assert report.sound and report.executable and report.faults == []
    report = example.check_tree(path)
    # Without a kitchen, what it takes is at hand: run here in the tree's
    # order, each input no earlier unit made.
    made, taken = set(), set()
    for u in tree.order:
        taken |= {o for o in u.inputs if o not in made}
        made |= set(u.outputs)
    assert set(report.at_hand) == taken


def test_a_broken_tree_is_not_sound_and_repair_mends_it(example, tmp_path):
    tree = example.search("tomato salad")
    units = tree.to_foon().split("//\n")[1:]
    assert len(units) > 2
    # Drop the first unit: a later one then lacks what it made.
    broken = tmp_path / "broken.txt"
    broken.write_text("".join("//\n" + u for u in units[1:]))
    report = example.check_tree(broken, kitchen=example_kitchen_path())
    assert not report.sound
    assert any(f["kind"] == "flow" for f in report.faults)
    fixed = example.repair_tree(broken, tmp_path / "fixed.txt", kitchen=example_kitchen_path())
    assert fixed.sound
    assert example.check_tree(tmp_path / "fixed.txt", kitchen=example_kitchen_path()).sound


def example_kitchen_path():
    return EXAMPLE / "kitchen.json"


def test_bad_tree_file_raises_with_its_name(example, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("[{\"input_nodes\": [")
    with pytest.raises(foon.ParseError) as e:
        example.check_tree(bad)
    assert e.value.file == str(bad) and e.value.line == 1


def test_a_malformed_unit_is_a_form_fault(example, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("[{\"input_nodes\": 3}]")
    report = example.check_tree(bad)
    assert not report.sound and not report
    assert {f["kind"] for f in report.faults} >= {"form"}


@pytest.mark.parametrize("call", ["consolidate", "approx", "menu", "check_tree"])
def test_the_new_calls_release_the_gil(shared, generated, call):
    """A Python thread keeps running while the call runs in Rust."""
    run = {
        "consolidate": lambda: shared.consolidate(generated, repair=True),
        "approx": lambda: shared.approx(ingredients="salad: zucchini (sliced), tomato (chopped), feta cheese"),
        "menu": lambda: shared.menu(all=True),
        "check_tree": lambda: shared.check_tree(candidate_files(generated, 1)[0]),
    }[call]
    assert ticks_inside(run) > 0


def test_consolidate_refuses_no_trees_and_other_searches(example, tmp_path):
    with pytest.raises(foon.UsageError, match="no candidate trees given"):
        example.consolidate([])
    with pytest.raises(foon.UsageError, match="expected min-cost, optimal or max-success"):
        example.consolidate(tmp_path, algorithm="ids")
    with pytest.raises(foon.UsageError, match="no candidate trees"):
        example.consolidate(tmp_path)
