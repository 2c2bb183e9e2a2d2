#!/usr/bin/env bash
# Install the exact tested environment into a virtual environment: every transitive
# dependency at the version and hash of requirements.lock (pip checks the hashes), then this
# package itself, editable, without letting pip resolve anything else. Used by both
# commands of the README.
#   - inside an active virtual environment ($VIRTUAL_ENV set): installs there;
#   - otherwise: creates ./.venv (once, with python3; PYTHON=python3.11 picks another) and
#     installs there. Use it with `. .venv/bin/activate`, or call .venv/bin/<command>.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${VIRTUAL_ENV:-}" ]; then
  py="$VIRTUAL_ENV/bin/python"
else
  if [ ! -x .venv/bin/python ]; then
    "${PYTHON:-python3}" -m venv .venv
  fi
  py=.venv/bin/python
fi
"$py" -m pip install --quiet --disable-pip-version-check -r requirements.lock
"$py" -m pip install --quiet --disable-pip-version-check --no-deps -e .
echo "nes-repro installed in $("$py" -c 'import sys; print(sys.prefix)')"
