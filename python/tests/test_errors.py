"""Bad input raises a foon.FoonError subclass that says where: file, line."""

import pytest

import foon
from conftest import EXAMPLE


def test_foon_file_defect_has_file_and_line(tmp_path):
    bad = tmp_path / "bad.txt"
    lines = (EXAMPLE / "foon.txt").read_text().splitlines()
    lines.insert(4, "Q\tnonsense")
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(foon.ParseError) as e:
        foon.load(bad)
    err = e.value
    assert isinstance(err, foon.FoonError)
    assert err.file == str(bad) and err.line == 5
    assert str(err).startswith(f"{bad}:5:")
    assert err.message and err.message in str(err)


def test_kitchen_file_defect_has_line_and_column(tmp_path):
    k = tmp_path / "kitchen.json"
    k.write_text('[{"label": "x"},\n {"label": 3}]\n')
    with pytest.raises(foon.ParseError) as e:
        foon.load(kitchen=k)
    assert (e.value.file, e.value.line) == (str(k), 2)
    assert e.value.column is not None


def test_in_memory_list_defect_names_the_entry():
    with pytest.raises(foon.ParseError) as e:
        foon.load(kitchen=[{"label": "a"}, {"label": "b"}, {"lab": "c"}])
    # One entry a line: line 3 is the third entry.
    assert (e.value.file, e.value.line) == ("<kitchen argument>", 3)
    assert "lab" in e.value.message


def test_bad_motion_rate(tmp_path):
    m = tmp_path / "motion.txt"
    m.write_text("chop\t0.5\nslice\tmuch\n")
    with pytest.raises(foon.ParseError) as e:
        foon.load(motions=m)
    assert (e.value.file, e.value.line) == (str(m), 2)


def test_missing_file():
    with pytest.raises(foon.FileError) as e:
        foon.load("/nonexistent/foon.txt")
    assert e.value.file == "/nonexistent/foon.txt" and e.value.line is None


def test_missing_file_in_data_directory(tmp_path):
    (tmp_path / "FOON.txt").write_text((EXAMPLE / "foon.txt").read_text())
    with pytest.raises(foon.FileError) as e:
        foon.load(tmp_path)
    assert e.value.file.endswith("kitchen.json")


def test_goal_not_in_the_foon(example):
    with pytest.raises(foon.GoalError) as e:
        example.search("unicorn")
    assert "unicorn" in str(e.value) and e.value.wants_full_object is False
    with pytest.raises(foon.GoalError):
        example.search({"label": "lemonade"})


def test_bad_arguments(example):
    with pytest.raises(foon.UsageError, match="unknown algorithm"):
        example.search("lemonade", "fastest")
    with pytest.raises(foon.UsageError, match="unknown field"):
        example.search({"label": "lemonade", "colour": "yellow"})
    with pytest.raises(foon.UsageError):
        example.search(42)
    with pytest.raises(foon.UsageError):
        foon.load(utensils=3)
    with pytest.raises(foon.UsageError):
        foon.load(level=7)
    with pytest.raises(foon.UsageError):
        example.experiment(algorithms=["ids", "nope"])
    with pytest.raises(foon.UsageError):
        example.draw(around="lemon", units="0-3")


def test_limits(example):
    with pytest.raises(foon.LimitError, match="more than the limit of 1"):
        example.draw(max_units=1)
