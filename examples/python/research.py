"""A researcher's session with foon from Python.

    python examples/python/research.py [DATA_DIR] [OUT_DIR]

DATA_DIR is a data directory (FOON.txt, kitchen.json, goal_nodes.json,
motion.txt, utensils.txt; default: $FOON_DATA, else the example embedded in
the package). It runs the paper's experiment, draws one tree to
OUT_DIR/tree.svg, and asks which goals a smaller kitchen still makes.
"""

import json
import os
import pathlib
import sys

import foon

data_dir = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("FOON_DATA")
out = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else "research-out")
out.mkdir(exist_ok=True)

# 1. Load: a data directory, or the embedded example.
data = foon.load(data_dir) if data_dir else foon.load()
print(data)

# 2. The paper's experiment: its three algorithms as it defines them, its
#    published figures beside ours (the goals it used, where the data has them).
paper_goals = pathlib.Path(data_dir, "paper_goals.json") if data_dir else None
paper_data = foon.load(data_dir, goals=paper_goals) if paper_goals and paper_goals.exists() else data
run = paper_data.experiment(algorithms=["ids", "gbfs-success", "gbfs-inputs"], paper=True)
print(run.table())
try:
    df = run.to_pandas()
    print(df.groupby("algorithm")["units"].mean())
except ImportError:
    pass  # pandas is optional

# 3. One tree, drawn: the smallest executable one for the first goal that
#    can be made.
goal = next((g for g in data.goals if not data.cannot_make(g)), data.goals[0])
tree = data.search(goal, "optimal")
(out / "tree.svg").write_text(tree.to_svg())
if isinstance(tree, foon.TaskTree):
    print(f"{goal.label}: {len(tree)} units, p = {tree.probability:.3g}")
    for step, unit in enumerate(tree.order, 1):
        print(f"  {step}. {unit.motion}: {', '.join(o.label for o in unit.inputs)}")
else:
    print(tree.why)

# 4. Every goal against a custom kitchen (the data's kitchen less its first
#    entry; for the example, a shorter one without olive oil, flour or pan):
#    which goals can still be made, and what would the others need added?
kitchen_file = pathlib.Path(data_dir, "kitchen.json") if data_dir else None
kitchen = json.loads(kitchen_file.read_text()) if kitchen_file else [
    {"label": "tomato", "states": ["whole"]}, {"label": "cucumber", "states": ["whole"]},
    {"label": "knife"}, {"label": "bowl", "states": ["empty"]}, {"label": "spoon"},
    {"label": "lemon", "states": ["whole"]}, {"label": "squeezer"},
    {"label": "water", "container": "jug"}, {"label": "sugar", "container": "jar"},
]
smaller = foon.load(data_dir, kitchen=kitchen[1:]) if data_dir else foon.load(kitchen=kitchen)
for g in smaller.goals:
    answer = smaller.search(g, "optimal")
    if answer:
        print(f"  {g.label:30} {len(answer):3} units")
    elif isinstance(answer, foon.CannotMake):
        add = ", ".join(o.label for o in answer.why.additions or []) or "?"
        print(f"  {g.label:30} cannot be made; add: {add}")
