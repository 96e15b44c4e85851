"""Loads and ticks foon's BehaviorTree.CPP export of every shared goal in
BehaviorTree.CPP itself (through the behaviortreepy binding), with stub
actions that record their order, and checks that order against the tree.

The dependencies are read from `foon search --format json` (the steps'
inputs and outputs), not from the export: a unit needing an object that
some unit of the tree outputs must tick after at least one such unit.

Usage: tick.py FOON_BINARY DATA_DIR
"""

import json
import subprocess
import sys

import behaviortreepy as bt


def key(o):
    """An object as comparable data: label, states, ingredients, container."""
    return (o["label"], tuple(sorted(o["states"])), tuple(sorted(o["ingredients"])), o["container"])


def required(inputs, utensils):
    """The inputs a unit needs (docs/rules.md): all but a utensil holding one
    ingredient that is itself an input, in that utensil."""
    def held(o):
        return (o["label"] in utensils and len(o["ingredients"]) == 1
                and any(b["label"] == o["ingredients"][0] and b["container"] == o["label"] for b in inputs))
    return [o for o in inputs if not held(o)]


def run(foon, *args):
    return subprocess.run([foon, *args], capture_output=True, text=True)


def main():
    foon, data = sys.argv[1], sys.argv[2]
    goals = json.load(open(f"{data}/goal_nodes.json"))
    kitchen = {key(o) for o in json.load(open(f"{data}/kitchen.json"))}
    utensils = {line.strip() for line in open(f"{data}/utensils.txt") if line.strip() and not line.startswith("#")}
    ticked_goals = 0
    failures = []
    for goal in goals:
        g = json.dumps(goal)
        found = run(foon, "search", "--data", data, "--goal-json", g, "-a", "optimal", "--format", "json")
        if found.returncode == 1:
            continue  # cannot be made: nothing to export
        if found.returncode != 0:
            failures.append(f"{goal['label']}: search failed: {found.stderr}")
            continue
        answer = json.loads(found.stdout)
        # Each step's objects in full (the "tree" key, in the steps' order).
        steps = [
            {"unit": st["unit"], "inputs": [key(o) for o in required(t["inputs"], utensils)],
             "outputs": [key(o) for o in t["outputs"]]}
            for st, t in zip(answer["steps"], answer["tree"])
        ]
        exported = run(foon, "export", "bt", "--data", data, "--goal-json", g, "--no-ports")
        with_ports = run(foon, "export", "bt", "--data", data, "--goal-json", g)
        if exported.returncode != 0 or with_ports.returncode != 0:
            failures.append(f"{goal['label']}: export failed: {exported.stderr}{with_ports.stderr}")
            continue
        order = []
        factory = bt.BehaviorTreeFactory()

        def record(node):
            order.append(int(node.name().split()[0][1:]))
            return bt.NodeStatus.SUCCESS

        factory.register_simple_action("FoonUnit", record)
        tree = factory.create_tree_from_text(exported.stdout)
        status = tree.tick_while_running()
        label = goal["label"]
        if status != bt.NodeStatus.SUCCESS:
            failures.append(f"{label}: the tree ended {status}")
            continue
        units = [s["unit"] for s in steps]
        if sorted(order) != sorted(units):
            failures.append(f"{label}: ticked {sorted(order)}, the tree has {sorted(units)}")
            continue
        at = {u: k for k, u in enumerate(order)}
        makers = {}
        for s in steps:
            for o in s["outputs"]:
                if o not in s["inputs"]:
                    makers.setdefault(o, []).append(s["unit"])
        for s in steps:
            for o in s["inputs"]:
                if o in kitchen:
                    continue  # at hand from the start
                ms = [m for m in makers.get(o, []) if m != s["unit"]]
                if ms and not any(at[m] < at[s["unit"]] for m in ms):
                    failures.append(f"{label}: unit {s['unit']} ticked before every maker of {o} ({ms})")
        # The ported form names every unit with its motion.
        for s in steps:
            if f'unit="{s["unit"]}" motion="' not in with_ports.stdout:
                failures.append(f"{label}: unit {s['unit']} has no ports in the export")
        ticked_goals += 1
    for f in failures:
        print("FAIL", f)
    print(f"behavior trees: {ticked_goals} goals ticked in BehaviorTree.CPP {bt.__version__} (behaviortreepy)")
    print(f"{ticked_goals - len(set(f.split(':')[0] for f in failures))} passed, {len(set(f.split(':')[0] for f in failures))} failed")
    sys.exit(1 if failures or ticked_goals == 0 else 0)


if __name__ == "__main__":
    main()
