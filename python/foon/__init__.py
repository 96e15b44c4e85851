"""foon: task-tree retrieval in functional object-oriented networks (FOONs).

The same engine as the ``foon`` command, one import away::

    import foon
    data = foon.load()                      # the embedded example
    tree = data.search("tomato salad")      # optimal: fewest units, proven
    print(tree.units, tree.executable, tree.probability)
    print(tree.to_json())                   # as `foon search --format json`

``foon.load(dir)`` loads a data directory (FOON.txt, kitchen.json,
goal_nodes.json, motion.txt, utensils.txt). A goal that cannot be made is
answered with a ``foon.CannotMake`` value (its ``.why`` says why); bad input
raises a ``foon.FoonError`` subclass carrying ``file`` and ``line``.

Everything here is the native module ``foon._foon``, a thin layer over the
foon library's API: see ``help(foon.Dataset)``.
"""

from ._foon import (
    ALGORITHMS,
    Answer,
    CannotMake,
    Cause,
    Dataset,
    Experiment,
    FileError,
    Finding,
    FoonError,
    GoalError,
    Lack,
    LimitError,
    LintReport,
    NotInFoon,
    Object,
    ParseError,
    Picture,
    PlanCheck,
    TaskTree,
    Unit,
    UsageError,
    Why,
    __version__,
    export_pddl,
    lint,
    merge,
)

#: Loads a dataset: the same as Dataset.load (see its help).
load = Dataset.load

__all__ = [
    "ALGORITHMS",
    "Answer",
    "CannotMake",
    "Cause",
    "Dataset",
    "Experiment",
    "FileError",
    "Finding",
    "FoonError",
    "GoalError",
    "Lack",
    "LimitError",
    "LintReport",
    "NotInFoon",
    "Object",
    "ParseError",
    "Picture",
    "PlanCheck",
    "TaskTree",
    "Unit",
    "UsageError",
    "Why",
    "__version__",
    "export_pddl",
    "lint",
    "load",
    "merge",
]
