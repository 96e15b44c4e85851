#!/usr/bin/env python3
"""Schedules every goal of a data directory's goal_nodes.json on two arms
and on a robot and a person, and prints one row per goal and agent pair:
units, makespan, bound, proven, search nodes and the answer's own time.

    cargo build --release
    scripts/schedule-bench.py [FOON_BINARY] [DATA_DIR] [--json]

Defaults: target/release/foon and $FOON_DATA (else /work/shared/foon).
`ms` is the answer's "seconds" (the whole search inside the binary, wall
clock, not the process start or the data load); `cpu ms` is the whole
process's user and system time (the data load included, about 10 ms),
which a busy machine inflates less. Each goal runs once, in turn; run it
twice to see the noise.
"""
import json
import os
import resource
import subprocess
import sys

PAIRS = [("two arms", "left-arm,right-arm"), ("robot+person", "robot,person")]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    as_json = "--json" in sys.argv[1:]
    binary = args[0] if args else "target/release/foon"
    data = args[1] if len(args) > 1 else os.environ.get("FOON_DATA", "/work/shared/foon")
    with open(os.path.join(data, "goal_nodes.json")) as f:
        goals = [g["label"] for g in json.load(f)]
    rows = []
    for g in goals:
        for pair, agents in PAIRS:
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            run = subprocess.run(
                [binary, "schedule", "--data", data, "--goal", g,
                 "--agents", agents, "--format", "json"],
                capture_output=True, text=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            row = {"goal": g, "agents": pair, "status": run.returncode,
                   "cpu_ms": round(cpu * 1000)}
            try:
                d = json.loads(run.stdout)
            except ValueError:
                row["error"] = run.stderr.strip().splitlines()[-1:] or ["no output"]
                rows.append(row)
                continue
            row["outcome"] = d.get("outcome")
            row["ms"] = round(d["seconds"] * 1000, 1)
            if d.get("outcome") == "scheduled":
                row.update(units=len(d["schedule"]), makespan=d["makespan"],
                           bound=d["lower_bound"], proven=d["proven"],
                           trees=d["trees"], nodes=d["nodes"])
            rows.append(row)
    if as_json:
        for r in rows:
            print(json.dumps(r))
        return
    print("| goal | agents | units | makespan (s) | bound (s) | proven | trees | nodes | ms | cpu ms |")
    print("|---|---|---:|---:|---:|---|---:|---:|---:|---:|")
    for r in rows:
        if r.get("outcome") == "scheduled":
            print("| {goal} | {agents} | {units} | {makespan:g} | {bound:g} | {p} | {trees} | {nodes} | {ms} | {cpu_ms} |"
                  .format(p="yes" if r["proven"] else "no", **r))
        else:
            what = r.get("outcome") or "error: " + " ".join(r.get("error", []))
            print("| {} | {} | {} | | | | | | {} | {} |".format(
                r["goal"], r["agents"], what, r.get("ms", ""), r["cpu_ms"]))
    for pair, _ in PAIRS:
        got = [r for r in rows if r["agents"] == pair and r.get("outcome") == "scheduled"]
        proven = [r for r in got if r["proven"]]
        fast = [r for r in proven if r["ms"] < 50]
        print(f"# {pair}: {len(got)} scheduled, {len(proven)} proven, {len(fast)} proven under 50 ms")


if __name__ == "__main__":
    main()
