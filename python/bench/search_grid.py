"""The Python side of python/bench/compare.sh: every goal of the shared data
with the five default algorithms through foon.Dataset.search, as the Rust
bench does through Dataset::search. Prints the median and fastest of
`--runs` timed runs after one untimed one."""

import argparse
import os
import statistics
import time

import foon

ALGORITHMS = ["ids", "gbfs-success", "gbfs-inputs", "optimal", "max-success"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=50)
    ap.add_argument("--grids", type=int, default=None,
                    help="run the grid this many times, untimed, and stop (for callgrind)")
    ap.add_argument("--data", default=os.environ.get("FOON_DATA", "../shared/foon"))
    args = ap.parse_args()
    data = foon.load(args.data)
    goals = data.goals

    def grid():
        for g in goals:
            for a in ALGORITHMS:
                data.search(g, a)

    if args.grids is not None:
        for _ in range(args.grids):
            grid()
        return
    grid()
    times = []
    for _ in range(args.runs):
        start = time.perf_counter()
        grid()
        times.append(time.perf_counter() - start)
    print(f"search: {len(goals)} goals x {len(ALGORITHMS)} algorithms (Python): "
          f"median {statistics.median(times) * 1e3:.2f} ms, fastest {min(times) * 1e3:.2f} ms "
          f"over {args.runs} runs")


if __name__ == "__main__":
    main()
