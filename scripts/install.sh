#!/usr/bin/env bash
# Install the exact tested environment: every transitive dependency at the version and hash
# of requirements.lock (pip checks the hashes), then this package itself, editable, without
# letting pip resolve anything else. Used by both commands of the README.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m pip install --quiet --disable-pip-version-check -r requirements.lock
python3 -m pip install --quiet --disable-pip-version-check --no-deps -e .
