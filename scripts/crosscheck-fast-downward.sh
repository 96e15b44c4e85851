#!/usr/bin/env bash
# Cross-checks foon's `optimal` search against Fast Downward (A* with the
# admissible LM-cut heuristic, an optimal planner): every goal of the shared
# data whose optimal tree has at most 30 units is exported as PDDL, solved,
# and the plan length compared with our optimum; goals we call unreachable
# must be proved unsolvable. Writes docs/crosscheck.md. Options are those of
# scripts/crosscheck_fast_downward.py (--help).
#
# Needs python3 with venv and pip; installs the planner (the `up-fast-downward`
# wheel carries it compiled) and the `pddl` parser from PyPI into a virtual
# environment under the target directory (`CARGO_TARGET_DIR` or target/).
# Exit status: 0 all agree, 1 a disagreement, 2 a setup problem.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-python3}"
# Versions this was checked with; override to try others.
PACKAGES="${CROSSCHECK_PACKAGES:-up-fast-downward==1.0.0 pddl==0.5.1}"

if ! command -v "$PY" >/dev/null; then
    echo "error: $PY not found (set PYTHON to a python3 with pip)" >&2
    exit 2
fi
has() { "$1" -c "import importlib.util, sys; sys.exit(importlib.util.find_spec('$2') is None)"; }
# The planner and the parser go into a virtual environment of our own under
# the target directory, never into the system's Python.
TARGET="${CARGO_TARGET_DIR:-target}"
VENV="$TARGET/crosscheck-venv"
if ! { [ -x "$VENV/bin/python" ] && has "$VENV/bin/python" up_fast_downward && has "$VENV/bin/python" pddl; }; then
    echo "installing $PACKAGES with pip into $VENV" >&2
    # shellcheck disable=SC2086 # one word per package
    if ! { "$PY" -m venv "$VENV" &&
        "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check $PACKAGES; }; then
        echo "error: pip could not install $PACKAGES into $VENV (needs PyPI and python3-venv)" >&2
        exit 2
    fi
fi
PY="$VENV/bin/python"
# `--setup`: only the environment (.ci/run fetches it while the crate compiles).
if [ "${1:-}" = --setup ]; then exit 0; fi

# FOON_PROFILE=debug reuses the binary `cargo test` builds (saves a release
# build; the searches take milliseconds either way).
PROFILE="${FOON_PROFILE:-release}"
case "$PROFILE" in
    release) build=(cargo build --release --quiet --bin foon) ;;
    debug) build=(cargo build --quiet --bin foon) ;;
    *) echo "error: FOON_PROFILE must be release or debug, not $PROFILE" >&2; exit 2 ;;
esac
if ! "${build[@]}"; then
    echo "error: ${build[*]} failed" >&2
    exit 2
fi
exec "$PY" scripts/crosscheck_fast_downward.py --foon "$TARGET/$PROFILE/foon" "$@"
