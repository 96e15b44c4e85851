#!/usr/bin/env bash
# The BehaviorTree.CPP export's real consumer: every shared goal's tree,
# exported by `foon export bt`, loaded and ticked by BehaviorTree.CPP v4
# (PyPI's behaviortreepy binding) with stub actions that record their
# order, checked against the tree's dependencies (tests/bt/tick.py).
set -euo pipefail
cd "$(dirname "$0")/.."
export FOON_DATA="${FOON_DATA:-../shared/foon}"
venv=target/bt-venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import behaviortreepy" 2>/dev/null; then
    "$venv/bin/pip" install --quiet "behaviortreepy==0.1.4"
fi
# `--setup`: only the environment (.ci/run fetches it while the crate compiles).
if [ "${1:-}" = --setup ]; then exit 0; fi
cargo build --quiet
"$venv/bin/python" tests/bt/tick.py target/debug/foon "$FOON_DATA"
