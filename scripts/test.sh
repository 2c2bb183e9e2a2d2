#!/usr/bin/env bash
# The README's test command. On a fresh machine it installs the package (pinned ranges of
# pyproject.toml, test extra), runs the test suite, then the quick-profile pipeline and the
# reproduction check (every claim must have the verdict recorded in config/claims.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install --quiet --disable-pip-version-check -e ".[test]"
python3 -m pytest -q
snakemake --cores 2 --profile profiles/quick --forceall --quiet rules
nes-repro check-claims results/claims.json
