#!/usr/bin/env bash
# CI for the Python package (docs/python.md): a virtual environment filled
# from PyPI (maturin, pytest, pandas and IPython for the DataFrame and
# notebook tests, Dask for the example that maps approx over a corpus,
# mypy for the stubs), the extension's formatting and lints checked, the
# package built and installed by `pip install .` — in cargo's dev profile,
# as CI checks behaviour, not speed — then pytest on python/tests, which
# compares with the CLI built by `cargo test`.
set -euo pipefail
cd "$(dirname "$0")/.."
export FOON_DATA="${FOON_DATA:-../shared/foon}"
venv=target/python-venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet --disable-pip-version-check "maturin>=1.9,<2" pytest pandas ipython mypy "dask>=2024"
# `--setup`: only the environment (.ci/run fetches it while the crate compiles).
if [ "${1:-}" = --setup ]; then exit 0; fi
cargo build --quiet --bin foon
# The extension is its own workspace: the root's fmt and clippy miss it.
cargo fmt --manifest-path python/Cargo.toml -- --check
cargo clippy --quiet --manifest-path python/Cargo.toml --lib -- -D warnings
PATH="$PWD/$venv/bin:$PATH" MATURIN_PEP517_ARGS="--profile dev" "$venv/bin/pip" install --quiet --disable-pip-version-check \
    --no-build-isolation --force-reinstall --no-deps .
# The stubs say what the module has (mypy's stubtest, against the import).
"$venv/bin/python" -m mypy.stubtest foon
# The installed package is what the tests import (python/ is not on sys.path).
FOON_BIN="$PWD/target/debug/foon" "$venv/bin/python" -m pytest -q -p no:cacheprovider \
    --rootdir python/tests python/tests
