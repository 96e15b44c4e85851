"""Fixtures: the embedded example, the shared data (FOON_DATA), the CLI."""

import json
import os
import pathlib
import subprocess

import pytest

import foon

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "kitchen"
ALGORITHMS = ["ids", "gbfs-success", "gbfs-inputs", "optimal", "max-success"]


@pytest.fixture(scope="session")
def example():
    return foon.load()


@pytest.fixture(scope="session")
def example_kitchen():
    """The example's kitchen, read here with json (not through foon)."""
    return json.loads((EXAMPLE / "kitchen.json").read_text())


@pytest.fixture(scope="session")
def shared_dir():
    """The shared data directory; the tests needing it are skipped without FOON_DATA."""
    d = os.environ.get("FOON_DATA")
    if not d:
        pytest.skip("needs FOON_DATA, the shared data")
    return pathlib.Path(d).resolve()


@pytest.fixture(scope="session")
def shared(shared_dir):
    return foon.load(shared_dir)


@pytest.fixture(scope="session")
def cli():
    """Runs the `foon` command (FOON_BIN, else target/debug or target/release)."""
    exe = os.environ.get("FOON_BIN")
    if not exe:
        for profile in ("debug", "release"):
            p = ROOT / "target" / profile / "foon"
            if p.exists():
                exe = str(p)
                break
    if not exe:
        pytest.skip("needs the foon binary: cargo build, or FOON_BIN")

    def run(*args, check=True):
        r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode not in (0, 1):
            raise AssertionError(f"foon {' '.join(map(str, args))}: {r.returncode}: {r.stderr}")
        return r

    return run


def without_time(d):
    """A JSON answer without its one varying key."""
    d = dict(d)
    d.pop("time_ms", None)
    return d


def ticks_inside(call):
    """How many times a Python thread ran while `call()` ran. Were the GIL
    held for the whole call, none could fall inside it."""
    import threading
    import time

    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    t = threading.Thread(target=tick)
    t.start()
    try:
        time.sleep(0.01)
        start = time.perf_counter()
        call()
        end = time.perf_counter()
    finally:
        stop.set()
        t.join()
    return sum(start < x < end for x in ticks)
