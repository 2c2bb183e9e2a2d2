#!/usr/bin/env bash
# The README's test command. On a fresh machine it installs the locked environment
# (scripts/install.sh: requirements.lock, then the package, into the active virtual
# environment or ./.venv), lints (ruff check, ruff format --check), runs the test suite, then
# the quick-profile pipeline and the claims check (every claim must have the verdict
# recorded in config/claims.yaml), then the reproduction check: the full configuration
# (and the atlas, when its tables or previews are committed) is rebuilt
# in a second scratch copy from which the published results (REPORT.md, figures/data/*.csv,
# docs/figures/*.png) were removed, and scripts/check_reproduction.py compares each
# committed one with its fresh rebuild within the tolerances of config/reproduction.yaml.
# The pipelines run in scratch copies of the tree so that they never overwrite the
# results/ and figures/ of the main job; the quick run's report, claims and PDFs are copied
# to ci-artifacts/, the reproduction check's differences to ci-artifacts/reproduction.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
top=$(pwd)
bash scripts/install.sh
if [ -z "${VIRTUAL_ENV:-}" ]; then
  # shellcheck disable=SC1091
  . .venv/bin/activate
fi
ruff check .
ruff format --check .
python3 -m pytest -q
work=$(mktemp -d)
full=$(mktemp -d)
trap 'rm -rf "$work" "$full"' EXIT
git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$work"
(cd "$work" && snakemake --cores 2 --profile profiles/quick)
mkdir -p ci-artifacts/figures
cp "$work"/REPORT.md "$work"/results/claims.json ci-artifacts/
cp "$work"/figures/*.pdf ci-artifacts/figures/
nes-repro check-claims ci-artifacts/claims.json

git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$full"
(
  cd "$full"
  rm -f REPORT.md figures/data/*.csv docs/figures/*.png
  snakemake --cores 2
  if [ -n "$(git -C "$top" ls-files figures/data/atlas_\*.csv docs/figures/atlas_\*.png)" ]; then
    snakemake atlas --cores 2
  fi
)
python3 scripts/check_reproduction.py . "$full" | tee ci-artifacts/reproduction.txt
