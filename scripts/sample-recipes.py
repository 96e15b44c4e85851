#!/usr/bin/env python3
"""Draw a judging sample from the shared recipes: N per dish type, by a seed.

The seed is written in the judged document, so anyone can draw the same sample:
    scripts/sample-recipes.py --seed 2312 --per-type 5 ../shared/recipes
prints one path per line, grouped by dish type in sorted order.
"""
import argparse
import pathlib
import random
import signal


def main() -> None:
    # A reader that stops early (`| head`) ends the script quietly.
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--per-type", type=int, default=5)
    parser.add_argument("recipes", type=pathlib.Path)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    for kind in sorted(p for p in args.recipes.iterdir() if p.is_dir()):
        files = sorted(kind.glob("*.json"))
        for path in sorted(rng.sample(files, min(args.per_type, len(files)))):
            print(path)


if __name__ == "__main__":
    main()
