#!/usr/bin/env bash
# The README's test command: installs the package with its test extra, then runs the
# test suite (fast tests plus the slow ones; the whole run stays well under 20 minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install --quiet --disable-pip-version-check -e ".[test]"
python3 -m pytest -q
