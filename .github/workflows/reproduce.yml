# Reproduction check for forks on a forge: a thin wrapper around .ci/run (the README's
# test command: tests, quick-profile pipeline, claims check), plus the report as artifacts.
name: reproduce
on:
  push:
  pull_request:
  workflow_dispatch:
jobs:
  reproduce:
    runs-on: ubuntu-latest
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Tests, quick pipeline and claims check
        run: bash .ci/run
      - name: Upload report, claims and figures
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: reproduction-report
          path: |
            ci-artifacts/REPORT.md
            ci-artifacts/claims.json
            ci-artifacts/figures/*.pdf
