#!/usr/bin/env bash
# The README's test command. On a fresh machine it installs the locked environment
# (scripts/install.sh: requirements.lock, then the package), lints (ruff check, ruff format
# --check), runs the test suite, then the quick-profile pipeline and the reproduction check
# (every claim must have the verdict recorded in config/claims.yaml).
# The quick pipeline runs in a scratch copy of the tree so that it never overwrites the
# full-configuration results/ and figures/ of the main job; its report, claims and PDFs
# are copied to ci-artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
top=$(pwd)
bash scripts/install.sh
ruff check .
ruff format --check .
python3 -m pytest -q
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$work"
(cd "$work" && snakemake --cores 2 --profile profiles/quick --quiet rules)
mkdir -p ci-artifacts/figures
cp "$work"/REPORT.md "$work"/results/claims.json ci-artifacts/
cp "$work"/figures/*.pdf ci-artifacts/figures/
nes-repro check-claims ci-artifacts/claims.json
