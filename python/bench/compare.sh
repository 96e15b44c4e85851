#!/usr/bin/env bash
# The Python package's speed beside the library's, in one run: the same 25
# goals x 5 algorithms through Dataset::search in Rust and through
# foon.Dataset.search from Python, both built in python/Cargo.toml's
# release profile (the one `pip install .` builds). Two measures:
#  1. time: criterion for Rust, then the Python script's median and fastest
#     of 200 runs, then Rust again (the machine is shared: the two Rust
#     figures bracket the Python one);
#  2. instructions (callgrind, which counts the same whatever the load):
#     each side run with 1 and with 3 grids after loading; the difference
#     over 2 is one grid's cost, start-up and loading cancelled.
# docs/benchmarks.md has the figures. Usage: python/bench/compare.sh [FOON_DATA]
set -euo pipefail
cd "$(dirname "$0")/../.."
FOON_DATA="$(cd "${1:-${FOON_DATA:-../shared/foon}}" && pwd)"
export FOON_DATA
venv=target/python-bench-venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check "maturin>=1.9,<2"
PATH="$PWD/$venv/bin:$PATH" "$venv/bin/pip" install --quiet --disable-pip-version-check \
    --no-build-isolation --force-reinstall --no-deps .
(cd python && cargo build --quiet --release --example search_grid)
rust_bench() {
    (cd python && cargo bench --quiet --bench search_grid -- --warm-up-time 2 --measurement-time 10) |
        grep -A1 '^search'
}
rust_bench
"$venv/bin/python" python/bench/search_grid.py --runs 200
rust_bench
if command -v valgrind >/dev/null; then
    count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 |
        sed -n 's/.*I *refs: *//p' | tr -d ,; }
    r1=$(count python/target/release/examples/search_grid "$FOON_DATA" 1)
    r3=$(count python/target/release/examples/search_grid "$FOON_DATA" 3)
    p1=$(count "$venv/bin/python" python/bench/search_grid.py --grids 1)
    p3=$(count "$venv/bin/python" python/bench/search_grid.py --grids 3)
    echo "instructions per grid: Rust $(((r3 - r1) / 2)), Python $(((p3 - p1) / 2))," \
        "ratio $(python3 -c "print(f'{($p3 - $p1) / ($r3 - $r1):.3f}')")"
fi
