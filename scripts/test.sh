#!/usr/bin/env bash
# The README's test command. On a fresh machine it installs the locked environment
# (scripts/install.sh: requirements.lock, then the package, into the active virtual
# environment or ./.venv), lints (ruff check, ruff format --check), then, one stage after
# the other so that no two of them share the 2 cores:
#   1. the test suite (pytest-xdist, 2 workers), but for the plan tests;
#   2. the reproduction build: the full configuration (and the atlas, when its tables or
#      previews are committed), in one Snakemake invocation on 2 cores, in a scratch copy of
#      the tree from which the published results (REPORT.md, figures/data/*.csv,
#      docs/figures/*.png) were removed, in another numerical environment than the one that
#      made the committed results;
#   3. the claims check (every claim of the full build must have the verdict recorded in
#      config/claims.yaml) and scripts/check_reproduction.py, which compares each published
#      result committed in HEAD (read from git, not from the working tree) with its fresh
#      rebuild as config/reproduction.yaml states;
#   4. the plan tests in that built tree (NES_REPRO_BUILT_TREE), so that the command pays for
#      one build: the jobs an edit plans and the full build's claims
#      (tests/test_workflow_plan.py), and that every claim's verdict moves when what it
#      measures is perturbed (tests/test_claims_mutation.py).
# The build runs in a scratch copy so that it never overwrites the results/ and figures/ of
# the main tree; its report, claims, PDFs and console log are copied to ci-artifacts/, the
# reproduction check's differences to ci-artifacts/reproduction.txt. Each stage prints its
# wall time and exit status; a failing test does not stop the build or the checks (which
# need only the build), and the last line sums up every stage's outcome.
set -euo pipefail
cd "$(dirname "$0")/.."
top=$(pwd)
t_all=$SECONDS
t_stage=$SECONDS
stage_done() {
  echo "== $1: $((SECONDS - t_stage)) s (total $((SECONDS - t_all)) s)"
  t_stage=$SECONDS
}

bash scripts/install.sh
if [ -z "${VIRTUAL_ENV:-}" ]; then
  # shellcheck disable=SC1091
  . .venv/bin/activate
fi
stage_done install
ruff check .
ruff format --check .
stage_done lint

full=$(mktemp -d)
trap 'rm -rf "$full"' EXIT
mkdir -p ci-artifacts/figures
git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$full"
targets=(all)
if [ -n "$(git ls-files figures/data/atlas_\*.csv docs/figures/atlas_\*.png)" ]; then
  targets+=(atlas)
fi
rm -f "$full"/REPORT.md "$full"/figures/data/*.csv "$full"/docs/figures/*.png
build_log="$top/ci-artifacts/build.log"

test_rc=0
python3 -m pytest -q -n 2 --dist loadfile -m "not plan" || test_rc=$?
stage_done "tests (exit $test_rc)"

# The reproduction build runs in another numerical environment than the one that made the
# committed results (OPENBLAS_CORETYPE=Haswell, numba's host target; README): another
# OpenBLAS kernel family and numba's generic target, so that every run proves that the
# published results reproduce on another machine, within config/reproduction.yaml.
ci_env=(OPENBLAS_CORETYPE=Sandybridge NUMBA_CPU_NAME=generic)
echo "build: ${ci_env[*]} snakemake ${targets[*]} --cores 2 in a scratch copy (console in ci-artifacts/build.log)"
build_rc=0
(cd "$full" && exec env -u OPENBLAS_L2_SIZE "${ci_env[@]}" snakemake "${targets[@]}" --cores 2) >"$build_log" 2>&1 || build_rc=$?
cat "$build_log"
stage_done "build (exit $build_rc)"
claims_rc=skipped
repro_rc=skipped
plan_rc=skipped
if [ "$build_rc" -eq 0 ]; then
  cp "$full"/REPORT.md "$full"/results/claims.json ci-artifacts/
  cp "$full"/figures/*.pdf ci-artifacts/figures/
  claims_rc=0
  nes-repro check-claims ci-artifacts/claims.json || claims_rc=$?
  stage_done "claims check (exit $claims_rc)"
  repro_rc=0
  python3 scripts/check_reproduction.py . "$full" | tee ci-artifacts/reproduction.txt || repro_rc=$?
  stage_done "reproduction check (exit $repro_rc)"
  # after the reproduction check: the plan tests edit (and restore) files of the built tree;
  # the mutation test only reads its results, so the two files run side by side, one worker each
  plan_rc=0
  NES_REPRO_BUILT_TREE="$full" python3 -m pytest -q -n 2 --dist loadfile -m plan tests/test_workflow_plan.py tests/test_claims_mutation.py || plan_rc=$?
  stage_done "plan tests in the built tree (exit $plan_rc)"
fi
echo "== outcome: tests $test_rc, build $build_rc, claims check $claims_rc, reproduction check $repro_rc, plan tests $plan_rc"
for rc in "$test_rc" "$build_rc" "$claims_rc" "$repro_rc" "$plan_rc"; do
  if [ "$rc" != 0 ]; then
    exit 1
  fi
done
