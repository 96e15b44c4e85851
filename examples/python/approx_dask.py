"""Approximate trees for a directory of recipes, mapped by Dask.

    python examples/python/approx_dask.py DATA_DIR RECIPES_DIR OUT.jsonl [--scheduler S] [--partitions N]

DATA_DIR is a data directory (FOON.txt, kitchen.json, ...); RECIPES_DIR holds
recipe files (`*.json`, searched recursively). Each line of OUT.jsonl is one
recipe's answer, `{"recipe": path, "found": bool, "answer": {...}}` with the
answer of `foon approx --recipe PATH --format json`, in the order of the
sorted paths whatever the scheduler.

Recipes are independent, so a bag of paths is split into partitions and each
partition loads the FOON once and answers its recipes in turn. The default
scheduler is Dask's threads (foon releases the GIL while it works); give
`--scheduler processes`, or a `dask.distributed` client's address with
`--scheduler tcp://HOST:PORT`, for a corpus the size of Recipe1M+: nothing
here depends on which. The output is written to a temporary file beside
OUT.jsonl and renamed over it only when every recipe is answered.
"""

import argparse
import json
import os
import pathlib
import tempfile

import dask.bag as db

import foon


def answer_partition(paths, data_dir):
    """One partition: the FOON loaded once, then each recipe in turn."""
    data = foon.load(data_dir)
    rows = []
    for path in paths:
        a = data.approx(recipe=path)
        rows.append({"recipe": path, "found": a.found, "answer": a.to_dict()})
    return rows


def approximate_all(data_dir, recipes_dir, scheduler="threads", partitions=None):
    """Every recipe of recipes_dir answered, in sorted order of its path."""
    paths = sorted(str(p) for p in pathlib.Path(recipes_dir).rglob("*.json"))
    if not paths:
        raise SystemExit(f"{recipes_dir}: no recipe files (*.json)")
    partitions = partitions or min(len(paths), 4 * (os.cpu_count() or 1))
    bag = db.from_sequence(paths, npartitions=partitions)
    rows = bag.map_partitions(answer_partition, str(data_dir))
    if scheduler.startswith("tcp://"):
        from dask.distributed import Client  # only for a cluster

        with Client(scheduler):
            return rows.compute()
    return rows.compute(scheduler=scheduler)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("data_dir")
    p.add_argument("recipes_dir")
    p.add_argument("out")
    p.add_argument("--scheduler", default="threads",
                   help="threads, processes, synchronous, or tcp://HOST:PORT")
    p.add_argument("--partitions", type=int, default=None)
    args = p.parse_args()
    rows = approximate_all(args.data_dir, args.recipes_dir, args.scheduler, args.partitions)
    out = pathlib.Path(args.out)
    with tempfile.NamedTemporaryFile("w", dir=out.parent or ".", delete=False,
                                     prefix=out.name + ".", suffix=".tmp") as f:
        for row in rows:
            f.write(json.dumps(row) + "\n")
    os.replace(f.name, out)
    found = sum(r["found"] for r in rows)
    print(f"{len(rows)} recipes, {found} with a tree -> {out}")


if __name__ == "__main__":
    main()
