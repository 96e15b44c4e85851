#!/usr/bin/env python3
"""Cross-check foon's `optimal` search against Fast Downward.

For every goal of the data's goal_nodes.json:
  * `foon search --algorithm optimal --format json` gives our optimum
    (fewest distinct units), or says the goal cannot be made;
  * goals whose optimum has at most --max-units units, and every goal we
    call unreachable, are exported with `foon export pddl`;
  * the `pddl` package (PyPI) must parse the domain and the problem, with
    one action per exported unit;
  * Fast Downward, `astar(lmcut())` (optimal), solves the task under a time
    limit: its plan length and cost must equal our optimum, and
    `foon check --plan` must find the plan executable; for a goal we call
    unreachable it must prove the task unsolvable.
With --consume the consume form is run as well: a plan, when there is one,
must cost at least our optimum (consuming only takes plans away) and be
executable; an unreachable goal must stay unsolvable; a time-out there is
reported as inconclusive, not as a failure.

Prints a table and writes it to docs/crosscheck.md (replaced atomically).
Exit status: 0 everything agrees, 1 some goal disagrees, 2 a setup problem.
Run it through scripts/crosscheck-fast-downward.sh, which installs the
Python packages and builds foon.
"""

import argparse
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# Fast Downward's exit codes (driver/returncodes.py).
FD_SUCCESS = 0
FD_UNSOLVABLE = (10, 11)  # proved by the translator, or by the search
FD_OUT_OF_TIME = (23,)


class SetupError(Exception):
    pass


def fast_downward_path():
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        raise SetupError("the Python package up-fast-downward is not installed (pip install up-fast-downward)")
    for loc in spec.submodule_search_locations:
        p = Path(loc) / "downward" / "fast-downward.py"
        if p.is_file():
            return p
    raise SetupError("up-fast-downward is installed but holds no downward/fast-downward.py")


def run(cmd, cwd=None, timeout=None):
    start = time.monotonic()
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as e:
        # The partial output comes as bytes whatever `text` says.
        def decode(b):
            return b.decode(errors="replace") if isinstance(b, bytes) else (b or "")
        return None, decode(e.stdout), decode(e.stderr), time.monotonic() - start
    return r.returncode, r.stdout, r.stderr, time.monotonic() - start


def slug(i, label):
    return f"{i:02d}-" + (re.sub(r"[^a-z0-9]+", "-", label.lower()).strip("-") or "goal")


class Checker:
    def __init__(self, args):
        self.args = args
        self.foon = str(Path(args.foon).resolve())
        self.data = str(Path(args.data).resolve())
        self.fd = fast_downward_path()
        try:
            import pddl  # noqa: F401
        except ImportError as e:
            raise SetupError(f"the Python package pddl is not installed (pip install pddl): {e}")
        if not Path(self.foon).is_file():
            raise SetupError(f"{self.foon}: no foon binary (cargo build --release)")
        if not (Path(self.data) / "goal_nodes.json").is_file():
            raise SetupError(f"{self.data}: no goal_nodes.json (set FOON_DATA or --data)")

    def foon_cmd(self, *args, goal):
        return [self.foon, *args, "--data", self.data, "--goal-json", json.dumps(goal)]

    def optimum(self, goal):
        """(units, cost, ms) for a goal we can make, None when we cannot."""
        rc, out, err, _ = run(self.foon_cmd("search", "--algorithm", "optimal", "--format", "json", goal=goal))
        if rc not in (0, 1):
            raise SetupError(f"foon search failed (exit {rc}): {err.strip()}")
        j = json.loads(out)
        if rc == 1:
            return None, j["time_ms"]
        return (j["units"], j["cost"]), j["time_ms"]

    def export(self, goal, out, consume):
        cmd = self.foon_cmd("export", "pddl", "--out", str(out), goal=goal)
        if consume:
            cmd.append("--consume")
        rc, stdout, err, _ = run(cmd)
        if rc != 0:
            raise Failure(f"foon export pddl failed (exit {rc}): {err.strip()}")
        m = re.search(r"(\d+) actions?\b", stdout)
        if not m:
            raise Failure(f"foon export pddl did not say how many actions it wrote: {stdout.strip()}")
        return int(m.group(1))

    def parse_pddl(self, out, actions, consume):
        from pddl import parse_domain, parse_problem

        try:
            domain = parse_domain(str(out / "domain.pddl"))
            problem = parse_problem(str(out / "problem.pddl"))
        except Exception as e:  # the parser raises many kinds; all are failures
            raise Failure(f"the pddl package cannot parse {out}: {type(e).__name__}: {e}")
        # The parser keeps actions and predicates in sets: a repeated name
        # would show as a smaller count.
        if len(domain.actions) != actions:
            raise Failure(f"{out}/domain.pddl: the pddl package reads {len(domain.actions)} actions, foon wrote {actions}")
        if problem.domain_name != domain.name:
            raise Failure(f"{out}/problem.pddl names domain {problem.domain_name}, the domain is {domain.name}")
        # The parser does not check that what is used is declared; do it here.
        declared = {p.name for p in domain.predicates}
        for a in domain.actions:
            used = predicates_in(a.precondition) | predicates_in(a.effect)
            if used - declared:
                raise Failure(f"{out}/domain.pddl: action {a.name} uses undeclared {sorted(used - declared)}")
            if str(a.effect).count("(increase (total-cost) 1)") != 1:
                raise Failure(f"{out}/domain.pddl: action {a.name} does not cost exactly 1: {a.effect}")
            if not consume and "(not " in str(a.effect):
                raise Failure(f"{out}/domain.pddl: action {a.name} deletes in the delete-free form: {a.effect}")
        used = predicates_in(problem.goal).union(*(predicates_in(f) for f in problem.init))
        if used - declared:
            raise Failure(f"{out}/problem.pddl uses undeclared {sorted(used - declared)}")

    def planner(self, out):
        """(exit code or None on a hard time-out, seconds, plan steps, plan cost)."""
        plan = out / "sas_plan"
        if plan.exists():
            plan.unlink()
        limit = self.args.time_limit
        cmd = [sys.executable, str(self.fd), "--overall-time-limit", f"{limit}s", "--plan-file", str(plan),
               "domain.pddl", "problem.pddl", "--search", "astar(lmcut())"]
        # A margin over the planner's own limit, for the translator's start-up.
        rc, stdout, stderr, secs = run(cmd, cwd=out, timeout=limit + 30)
        (out / "planner.log").write_text(stdout + stderr)
        steps, cost = None, None
        if rc == FD_SUCCESS:
            if not plan.is_file():
                raise Failure(f"Fast Downward reported a plan but wrote no {plan}")
            lines = plan.read_text().splitlines()
            steps = sum(1 for line in lines if line.strip().startswith("("))
            m = next((re.search(r";\s*cost\s*=\s*(\d+)", line) for line in lines if "cost" in line), None)
            cost = int(m.group(1)) if m else None
        return rc, secs, steps, cost

    def check_plan(self, goal, out):
        """foon check's exit code and its verdict line."""
        rc, stdout, err, _ = run(self.foon_cmd("check", "--plan", str(out / "sas_plan"), goal=goal))
        (out / "check.txt").write_text(stdout + err)
        lines = (stdout + err).strip().splitlines()
        verdict = next((line for line in lines if line.startswith(("executable:", "error:"))), " / ".join(lines))
        return rc, verdict

    def one_form(self, goal, ours, out, consume):
        """Runs one form for one goal; returns (cells, problem or None, inconclusive)."""
        actions = self.export(goal, out, consume)
        self.parse_pddl(out, actions, consume)
        rc, secs, steps, cost = self.planner(out)
        form = "consume" if consume else "delete-free"
        cell = {"actions": actions, "secs": secs, "steps": steps, "cost": cost, "rc": rc}
        if ours is None:
            if rc in FD_UNSOLVABLE:
                cell["result"] = "proved unsolvable"
                return cell, None, False
            if rc == FD_SUCCESS:
                crc, verdict = self.check_plan(goal, out)
                return cell, (f"{form}: the planner found a plan of {steps} steps for a goal we call unreachable "
                              f"(foon check exit {crc}, {verdict}); see {out}"), False
            return self.inconclusive(cell, rc, out, consume, "prove it unsolvable")
        units = ours[0]
        if rc in FD_UNSOLVABLE:
            if consume:
                cell["result"] = "unsolvable when consuming"
                return cell, None, False
            return cell, f"{form}: the planner proved the task unsolvable, but we made the goal with {units} units; see {out}", False
        if rc != FD_SUCCESS:
            return self.inconclusive(cell, rc, out, consume, "find a plan")
        crc, verdict = self.check_plan(goal, out)
        cell["checked"] = crc == 0
        if crc != 0:
            return cell, f"{form}: foon check --plan refuses the planner's plan (exit {crc}, {verdict}); see {out}/check.txt", False
        if consume:
            if steps < units or (cost is not None and cost < units):
                return cell, f"consume: a plan of {steps} steps (cost {cost}) beats our delete-free optimum {units}: impossible, see {out}", False
            cell["result"] = "ok"
            return cell, None, False
        if steps != units or cost != units:
            return cell, f"the planner's optimal plan has {steps} steps and cost {cost}, our optimum is {units} units; see {out}", False
        cell["result"] = "ok"
        return cell, None, False

    def inconclusive(self, cell, rc, out, consume, what):
        timed_out = rc is None or rc in FD_OUT_OF_TIME
        why = f"out of time ({self.args.time_limit} s)" if timed_out else f"Fast Downward exit {rc}"
        cell["result"] = why
        if consume and timed_out:
            return cell, None, True
        return cell, f"{'consume' if consume else 'delete-free'}: the planner did not {what}: {why}; see {out}/planner.log", False


class Failure(Exception):
    pass


def predicates_in(formula):
    """Names of the predicates in a formula or effect of the pddl package."""
    from pddl.logic.predicates import Predicate

    if isinstance(formula, Predicate):
        return {formula.name}
    names = set()
    for child in getattr(formula, "operands", ()):
        names |= predicates_in(child)
    if hasattr(formula, "argument"):
        names |= predicates_in(formula.argument)
    return names


def fmt_secs(s):
    return "" if s is None else f"{s:.2f}"


def table(rows, consume):
    head = ["goal", "our optimum (units)", "our time (ms)", "actions exported", "planner plan length",
            "planner cost", "planner time (s)", "plan executable (foon check)", "result"]
    if consume:
        head += ["consume: actions", "consume: plan length", "consume: time (s)", "consume: result"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        d = r.get("delete_free") or {}
        ours = r["ours"]
        opt = "cannot be made" if ours is None else str(ours[0])
        if r.get("skipped"):
            cells = [r["goal"], opt, f"{r['ms']:.1f}", "", "", "", "", "", r["skipped"]]
            if consume:
                cells += ["", "", "", ""]
        else:
            steps = "no plan" if d.get("steps") is None else str(d["steps"])
            cells = [r["goal"], opt, f"{r['ms']:.1f}", str(d.get("actions", "")), steps,
                     "" if d.get("cost") is None else str(d["cost"]), fmt_secs(d.get("secs")),
                     {True: "yes", False: "NO"}.get(d.get("checked"), ""),
                     "FAIL: " + r["failure"] if r.get("failure") else d.get("result", "")]
            if consume:
                c = r.get("consume") or {}
                cells += [str(c.get("actions", "")), "no plan" if c.get("steps") is None else str(c["steps"]),
                          fmt_secs(c.get("secs")), c.get("result", "")]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--foon", default="target/release/foon", help="the foon binary")
    ap.add_argument("--data", default=os.environ.get("FOON_DATA", "../shared/foon"),
                    help="data directory (default: $FOON_DATA, else ../shared/foon)")
    ap.add_argument("--max-units", type=int, default=30, help="skip reachable goals whose optimum is larger (default 30)")
    ap.add_argument("--time-limit", type=int, default=60, help="planner time limit per task, seconds (default 60)")
    ap.add_argument("--consume", action="store_true", help="also run the consume form (slow: its tasks are large)")
    ap.add_argument("--work", help="keep the exported tasks, plans and logs here (default: a temporary directory)")
    ap.add_argument("--markdown", default="docs/crosscheck.md", help="where to write the table ('' for nowhere)")
    args = ap.parse_args()

    started = time.monotonic()
    try:
        checker = Checker(args)
    except SetupError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    goals = json.loads((Path(checker.data) / "goal_nodes.json").read_text())
    tmp = None
    if args.work:
        work = Path(args.work)
        work.mkdir(parents=True, exist_ok=True)
    else:
        tmp = tempfile.mkdtemp(prefix="foon-crosscheck-")
        work = Path(tmp)

    rows, failures, inconclusive = [], [], 0
    for i, goal in enumerate(goals):
        label = goal["label"]
        try:
            ours, ms = checker.optimum(goal)
        except SetupError as e:
            print(f"error: {label}: {e}", file=sys.stderr)
            return 2
        row = {"goal": label, "ours": ours, "ms": ms}
        rows.append(row)
        if ours is not None and ours[0] > args.max_units:
            row["skipped"] = f"skipped (more than {args.max_units} units)"
            print(f"{label}: {ours[0]} units, skipped", file=sys.stderr)
            continue
        forms = [False, True] if args.consume else [False]
        for consume in forms:
            out = work / slug(i, label) / ("consume" if consume else "delete-free")
            try:
                cell, problem, inc = checker.one_form(goal, ours, out, consume)
            except Failure as e:
                cell, problem, inc = {}, str(e), False
            row["consume" if consume else "delete_free"] = cell
            inconclusive += inc
            if problem:
                row["failure"] = (row.get("failure", "") + "; " + problem).lstrip("; ")
                failures.append(f"{label}: {problem}")
        d = row.get("delete_free", {})
        line = (f"{label}: ours {'cannot be made' if ours is None else ours[0]}, planner "
                f"{d.get('steps') or 'no plan'} in {fmt_secs(d.get('secs'))} s")
        if args.consume:
            c = row.get("consume", {})
            line += f"; consume: {c.get('steps') or 'no plan'} in {fmt_secs(c.get('secs'))} s"
        print(f"{line}: {row.get('failure') or d.get('result')}", file=sys.stderr)

    elapsed = time.monotonic() - started
    covered = sum(1 for r in rows if not r.get("skipped"))
    text = table(rows, args.consume)
    summary = (f"{covered} goals checked, {len(rows) - covered} skipped, {len(failures)} failures"
               + (f", {inconclusive} inconclusive (consume form out of time)" if inconclusive else "")
               + f"; {elapsed:.1f} s in all")
    print(text)
    print(summary)
    if args.markdown:
        md = ("# Cross-check against Fast Downward\n\n"
              "Written by `scripts/crosscheck-fast-downward.sh`"
              + (" --consume" if args.consume else "")
              + f" on {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}: data `{args.data}`, "
              f"planner `astar(lmcut())` with a {args.time_limit} s limit, goals up to {args.max_units} units. "
              "Our time is that of `foon search --algorithm optimal` (search and check); "
              "the planner's is the wall time of `fast-downward.py` (translation, search, start-up). "
              "See docs/pddl.md.\n\n" + text + "\n" + summary + "\n")
        target = Path(args.markdown)
        part = target.with_name("." + target.name + ".tmp")
        part.write_text(md)
        os.replace(part, target)
    for f in failures:
        print(f"FAIL {f}", file=sys.stderr)
    if tmp and failures:
        # Keep what the messages point to.
        print(f"the exported tasks, plans and logs are kept in {work}", file=sys.stderr)
    elif tmp:
        shutil.rmtree(tmp, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
