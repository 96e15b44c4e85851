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

from ._foon import *  # noqa: F401,F403 (the classes, exceptions and functions)
from ._foon import Dataset, __version__  # noqa: F401

#: Loads a dataset: the same as Dataset.load (see its help).
load = Dataset.load
