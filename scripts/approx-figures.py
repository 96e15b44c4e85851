#!/usr/bin/env python3
"""Issue 23's structural figures from `foon approx --recipes DIR --format json`
(one JSON answer a line, then the summary line):

    target/release/foon approx --data ../shared/foon --recipes ../shared/recipes \
        --format json | scripts/approx-figures.py

refusals per type, splices by joining unit (beside a food of their role, or at
the end), substitutions whose two WordNet categories differ as written, and
the counts of dangling units, units making food from nothing, kept extras
and requested ingredients that do not reach the dish. With the recipes'
directory as its argument (`... | scripts/approx-figures.py ../shared/recipes`),
also the requested ingredients neither in the final dish, nor in `uncovered`,
nor in `used_in_cooking` (those are listed apart), and how many of them the
answer names in `unreached` (labels compared
lower-case, hyphens as spaces, a plural `s`/`es` dropped: close to, not the
same as, the tool's own singular rule).
"""
import collections
import json
import pathlib
import sys


def forms(label):
    l = label.strip().lower().replace("-", " ")
    out = {l}
    for suf in ("es", "s"):
        if l.endswith(suf):
            out.add(l[: -len(suf)])
    return out


def requested(recipes_dir):
    """Recipe id -> its ingredient labels."""
    out = {}
    for f in pathlib.Path(recipes_dir).rglob("*.json"):
        try:
            r = json.loads(f.read_text(encoding="utf-8-sig"))
        except (ValueError, OSError):
            continue
        if isinstance(r, dict) and "id" in r:
            out[r["id"]] = [i["object"] for i in r.get("ingredients", [])]
    return out


def main():
    rows = [json.loads(l) for l in sys.stdin if l.strip()]
    rows = [r for r in rows if not r.get("summary")]
    asked = requested(sys.argv[1]) if len(sys.argv) > 1 else None
    lost, longer, said_used = [], [], []
    refusals, types, joins = collections.Counter(), collections.Counter(), collections.Counter()
    dishes = collections.defaultdict(collections.Counter)
    differ, counts = [], collections.Counter()
    motions = collections.Counter()
    for r in rows:
        types[r["type"]] += 1
        if r["dish"] is None:
            refusals[r["type"]] += 1
            continue
        dishes[r["type"]][r["dish"]] += 1
        if asked is not None:
            g = r["goal_object"]
            have = set()
            for l in g["ingredients"] + [g["label"]] + [u["ingredient"] for u in r["uncovered"]]:
                have |= forms(l)
            # An item read as another label (`cream` as `whipped cream`)
            # is in the dish under that label.
            read_as = [(forms(x["ingredient"]), forms(x["as"])) for x in r.get("read_as", [])]
            # A substituted item is in the dish as the food that stands for
            # it (`egg ← egg white and yolk`).
            read_as += [(forms(s["to"]), forms(s["from"])) for s in r["substitutions"]]
            for i in asked.get(r["recipe"], []):
                under = [a for f, a in read_as if forms(i) & f]
                if not forms(i) & have and not any(a & have for a in under):
                    # Under a longer name of the FOON's (`egg` as `egg white
                    # and yolk`): counted apart, so that a loss is not hidden.
                    words = set(i.lower().split())
                    if any(words <= set(l.lower().split()) for l in g["ingredients"]):
                        longer.append(f'{r["recipe"]}: {i}')
                        continue
                    named = any(forms(i) & forms(u) for u in r["unreached"])
                    used = [u for u in r.get("used_in_cooking", []) if forms(i) & forms(u["ingredient"])]
                    if used:
                        # Said to be used on the way (a pan greased with
                        # the oil): reported, not lost.
                        said_used.append(f'{r["recipe"]}: {i} ({used[0]["joins"]}): {used[0]["why"]}')
                        continue
                    lost.append((f'{r["recipe"]}: {i}', named))
        for s in r["splices"]:
            joins["end" if s["role"] == "end" else "beside its role"] += 1
            motions[s["joins"].split(" → ")[0]] += 1
        for s in r["substitutions"]:
            if s["from_category"] != s["to_category"]:
                differ.append(f'{s["to"]} ← {s["from"]} ({s["to_category"]} ← {s["from_category"]})')
        for k in ("dangling", "from_nothing", "kept", "unreached"):
            counts[k] += len(r[k])
    print("recipes per type:", dict(sorted(types.items())))
    print("refusals per type:", dict(sorted(refusals.items())) or 0)
    print("splices by joining unit:", dict(joins))
    print("splices by the joining unit's motion:", dict(motions.most_common()))
    print("substitutions whose categories are written differently:", len(differ))
    for d in sorted(set(differ)):
        print("  ", d)
    print("counts:", dict(counts))
    if asked is not None:
        print(
            "requested ingredients neither in the dish nor in uncovered:",
            len(lost),
            "of which named in unreached:",
            sum(1 for _, n in lost if n),
        )
        for x, n in sorted(set(lost)):
            print("  ", x, "(unreached)" if n else "")
        print("requested ingredients used in the cooking, not in the dish (used_in_cooking):", len(said_used))
        for x in sorted(set(said_used)):
            print("  ", x)
        print("requested ingredients in the dish under a longer name:", len(longer))
        for x in sorted(set(longer)):
            print("  ", x)
    for t, c in sorted(dishes.items()):
        print(f"{t}: {c.most_common()}")


if __name__ == "__main__":
    main()
