#!/usr/bin/env bash
# The page of `foon serve` in headless Chromium (tests/browser/page.py): type
# "greek", pick greek salad, see the 25-unit optimal tree, open a unit's FOON
# lines, untick an ingredient and see the why-not name it, browse, open the
# experiment table. Installs Debian's chromium and chromium-driver when
# missing, and Selenium from PyPI into target/browser-venv; Selenium is handed
# the Debian driver, so it downloads nothing. Screenshots go to
# target/browser/ (PICTURES=docs/pictures to renew the kept ones).
set -euo pipefail
cd "$(dirname "$0")/.."
data="${FOON_DATA:-../shared/foon}"
if ! command -v chromium >/dev/null || ! [ -x /usr/bin/chromedriver ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
fi
venv=target/browser-venv
if ! "$venv/bin/python" -c "import selenium" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check "selenium==4.51.0"
fi
# `--setup`: only the environment (.ci/run fetches it while the crate compiles).
if [ "${1:-}" = --setup ]; then exit 0; fi
cargo build --quiet --bin foon
SE_OFFLINE=true "$venv/bin/python" tests/browser/page.py --foon target/debug/foon \
    --data "$data" --pictures "${PICTURES:-target/browser}"
