#!/usr/bin/env python3
"""A task tree in the list-of-units JSON form, printed as plain FOON text, for a judge to read
(the judging packets of docs/repair-judged.md). Usage: unit-list-to-foon-text.py TREE.json"""
import json, sys
def obj(o):
    out = ["O\t" + o["label"]]
    for s in o.get("states") or []:
        out.append("S\t" + s)
    if o.get("ingredients"):
        out.append("S\tcontains\t{" + ", ".join(o["ingredients"]) + "}")
    if o.get("container"):
        out.append("S\tin\t[" + o["container"] + "]")
    return out
units = json.load(open(sys.argv[1], encoding="utf-8-sig"))
lines = []
for u in units:
    for o in u.get("input_nodes", []):
        lines += obj(o)
    lines.append("M\t" + u["motion_node"])
    for o in u.get("output_nodes", []):
        lines += obj(o)
    lines.append("//")
print("\n".join(lines))
