"""foon.merge, foon.lint, foon.export_pddl: what the CLI writes."""

import json

import foon
from conftest import EXAMPLE


def test_lint_equals_the_cli(cli, shared_dir):
    report = foon.lint(shared_dir)
    theirs = json.loads(cli("lint", "--data", shared_dir, "--json").stdout)
    assert report.to_dict() == theirs
    assert len(report) == len(theirs["findings"]) > 0
    f = report.findings[0]
    assert f.kind in theirs["counts"] and f.at.startswith(str(shared_dir))
    assert str(report).endswith("\n")


def test_lint_in_memory_kitchen_enables_a_check():
    bare = foon.lint(foon=EXAMPLE / "foon.txt")
    assert any("kitchen" in n for n in bare.notes)
    with_kitchen = foon.lint(foon=EXAMPLE / "foon.txt", kitchen=EXAMPLE / "kitchen.json")
    assert len(with_kitchen.notes) < len(bare.notes)


def test_merge_writes_what_the_cli_writes(cli, shared_dir, tmp_path):
    sub = shared_dir / "subgraphs" / "FOON-111"
    # The shared subgraphs hold a defective unit: both leave it out.
    summary = foon.merge([sub], tmp_path / "py.txt", skip_bad_units=True)
    theirs = json.loads(cli("merge", sub, "-o", tmp_path / "cli.txt", "--json", "--skip-bad-units").stdout)
    assert summary["skipped_units"] > 0
    assert summary == theirs
    assert (tmp_path / "py.txt").read_bytes() == (tmp_path / "cli.txt").read_bytes()
    assert foon.load(tmp_path / "py.txt").unit_count == summary["unique_units"]


def test_merge_defect_names_file_and_line(tmp_path):
    (tmp_path / "a.txt").write_text("//\nO\tx\nM\tdo\nZ\ty\n")
    try:
        foon.merge(tmp_path, tmp_path / "out.txt")
    except foon.ParseError as e:
        assert e.file.endswith("a.txt") and e.line == 4
    else:
        raise AssertionError("a defect must raise")
    assert not (tmp_path / "out.txt").exists()


def test_export_pddl_writes_what_the_cli_writes(example, cli, tmp_path):
    w = foon.export_pddl(example, "lemonade", tmp_path / "py")
    assert w == example.export_pddl("lemonade", tmp_path / "py")
    assert w["actions"] > 0 and w["form"] == "delete-free" and w["cannot_make"] is False
    cli("export", "pddl", "--goal", "lemonade", "--out", tmp_path / "cli")
    for f in ("domain.pddl", "problem.pddl"):
        assert (tmp_path / "py" / f).read_text() == (tmp_path / "cli" / f).read_text()
    c = example.export_pddl("pancake", tmp_path / "pan", consume=True)
    assert c["form"] == "consume" and c["cannot_make"] is True


def test_draw(example, cli):
    p = example.draw(around="lemon", radius=1)
    assert p.title and p._repr_svg_() == p.to_svg()
    assert cli("draw", "--around", "lemon").stdout == p.to_svg()
    assert example.draw(units="0-2").to_dot().startswith("digraph")


def plan_of(units, domain):
    """A plan naming each unit's action, found in the exported domain by its
    `fu-<unit>-` prefix."""
    names = [line.split()[1] for line in domain.splitlines() if line.strip().startswith("(:action")]
    return "".join(f"({next(n for n in names if n.startswith(f'fu-{u.id}-'))})\n" for u in units)


def test_check_plan(example, cli, tmp_path):
    tree = example.search("lemonade", "optimal")
    w = example.export_pddl("lemonade", tmp_path)
    domain = w["domain"].read_text()
    good = tmp_path / "good_plan"
    good.write_text(plan_of(tree.order, domain) + "; cost = 4 (unit cost)\n")
    c = example.check_plan("lemonade", good)
    assert c and c.executable and c.repeated == 0 and c.out_of_order is None
    assert [u.id for u in c.steps] == [u.id for u in tree.order]
    assert str(c) == cli("check", "--goal", "lemonade", "--plan", good).stdout
    backwards = tmp_path / "backwards_plan"
    backwards.write_text(plan_of(reversed(tree.order), domain))
    c = example.check_plan("lemonade", backwards)
    assert not c and c.out_of_order is not None and c.out_of_order[0] == 0
    assert c.order is not None  # the units run, in another order
    bad = tmp_path / "bad_plan"
    bad.write_text(plan_of(tree.order[:1], domain) + "(nonsense)\n")
    try:
        example.check_plan("lemonade", bad)
    except foon.ParseError as e:
        assert e.file == str(bad) and e.line == 2
    else:
        raise AssertionError("a malformed plan must raise")
