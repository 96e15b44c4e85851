#!/usr/bin/env python3
"""Issue 23's structural figures from `foon approx --recipes DIR --format json`
(one JSON answer a line, then the summary line):

    target/release/foon approx --data ../shared/foon --recipes ../shared/recipes \
        --format json | scripts/approx-figures.py

refusals per type, splices by joining unit (beside a food of their role, or at
the end), substitutions whose two WordNet categories differ as written, and
the counts of dangling units, units making food from nothing, kept extras
and requested ingredients that do not reach the dish.
"""
import collections
import json
import sys


def main():
    rows = [json.loads(l) for l in sys.stdin if l.strip()]
    rows = [r for r in rows if not r.get("summary")]
    refusals, types, joins = collections.Counter(), collections.Counter(), collections.Counter()
    dishes = collections.defaultdict(collections.Counter)
    differ, counts = [], collections.Counter()
    for r in rows:
        types[r["type"]] += 1
        if r["dish"] is None:
            refusals[r["type"]] += 1
            continue
        dishes[r["type"]][r["dish"]] += 1
        for s in r["splices"]:
            joins["end" if s["role"] == "end" else "beside its role"] += 1
        for s in r["substitutions"]:
            if s["from_category"] != s["to_category"]:
                differ.append(f'{s["to"]} ← {s["from"]} ({s["to_category"]} ← {s["from_category"]})')
        for k in ("dangling", "from_nothing", "kept", "unreached"):
            counts[k] += len(r[k])
    print("recipes per type:", dict(sorted(types.items())))
    print("refusals per type:", dict(sorted(refusals.items())) or 0)
    print("splices by joining unit:", dict(joins))
    print("substitutions whose categories are written differently:", len(differ))
    for d in sorted(set(differ)):
        print("  ", d)
    print("counts:", dict(counts))
    for t, c in sorted(dishes.items()):
        print(f"{t}: {c.most_common()}")


if __name__ == "__main__":
    main()
