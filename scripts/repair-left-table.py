#!/usr/bin/env python3
"""Which faults the repair leaves on the shared candidate trees (issue 28).

Repairs each of the 30 shared candidates with the lab's lists and prints,
per tree, whether the repaired tree is executable and passes the checker's
rules, and the faults left (by kind), then a table of fault kinds, the
count of trees passing, and any motion of the cost list that a fix renamed
or dropped as unknown.

    python3 scripts/repair-left-table.py [FOON_BIN] [DATA] [TREES_DIR]

Defaults: target/debug/foon, /work/shared/foon, ../shared/generated_trees.
"""
import collections
import glob
import json
import os
import subprocess
import sys
import tempfile

foon = sys.argv[1] if len(sys.argv) > 1 else "target/debug/foon"
data = sys.argv[2] if len(sys.argv) > 2 else "/work/shared/foon"
trees = sys.argv[3] if len(sys.argv) > 3 else "../shared/generated_trees"
costs = os.path.join(trees, "motion_cost.json")
lab_motions = {m.lower() for m in json.load(open(costs))}

kinds = collections.Counter()
rules = executable = renamed = 0
paths = sorted(glob.glob(os.path.join(trees, "*", "*.json")))
paths = [p for p in paths if os.path.basename(os.path.dirname(p)).isdigit()]
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "r.json")
    for p in paths:
        r = subprocess.run(
            [foon, "check", "--tree", p, "--data", data, "--costs", costs,
             "--transitions", trees, "--repair", "-o", out, "--format", "json"],
            capture_output=True, text=True)
        if r.returncode == 2:
            print(f"{p}: refused: {r.stderr.strip()}")
            continue
        d = json.loads(r.stdout)
        rep = d["repaired"]
        name = os.path.relpath(p, trees)
        executable += rep["executable"]
        passed = not rep["faults"] and not d.get("goal_changed")
        rules += passed
        for f in d.get("fixes", []):
            msg = json.dumps(f).lower()
            if "unknown" in msg and any(f"`{m}`" in msg for m in lab_motions):
                renamed += 1
        left = collections.Counter(f["kind"] for f in rep["faults"])
        kinds.update(left)
        mark = "pass" if passed else "FAIL"
        if d.get("goal_changed"):
            mark += " (goal changed)"
        print(f"{name}: {mark} executable={rep['executable']} "
              + ", ".join(f"{k} {n}" for k, n in sorted(left.items())))
        for f in rep["faults"]:
            print(f"    unit {f['unit'] + 1}: {f['kind']}: {f['message']}")
print()
print("| fault kind left | count |")
print("|---|---|")
for k, n in sorted(kinds.items()):
    print(f"| {k} | {n} |")
print()
print(f"rules passed {rules}/{len(paths)}, executable {executable}/{len(paths)}, "
      f"cost-list motions renamed or dropped as unknown: {renamed}")
