#!/bin/bash
# erl2d on Slurm: the report after the trial arrays (docs/cluster.md). Submit it to run once
# every task of the arrays has succeeded:
#
#   RUNS="runs/thesis-erl runs/thesis-rl-only" GOLDEN=golden/thesis \
#     sbatch --dependency=afterok:ARRAY_JOB_ID[:ARRAY_JOB_ID...] tools/slurm/report.sbatch
#
# (tools/slurm/submit does this for you). `afterok` on an array job waits for every task,
# requeued ones included, and is never satisfied if a task fails or is cancelled: the report
# job then stays pending with reason DependencyNeverSatisfied, or is cancelled when submitted
# with --kill-on-invalid-dep=yes as tools/slurm/submit does. Rerun the task (docs/cluster.md)
# and submit the report again.
#
# Settings (environment variables):
#   RUNS     the run folders, separated by spaces (required)
#   REPORT   where report.md and the figures go (default: the first run folder)
#   GOLDEN   optional: a golden file or folder of goldens (golden/thesis) that every run folder
#            is checked against with `erl2d verify` after the report; a trial that differs
#            from its golden, or has none, fails the job (the report is written anyway)
#   ERL2D    the erl2d executable (default build/src/cli/erl2d)
#
#SBATCH --job-name=erl2d-report
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=slurm-%x-%j.out

set -euo pipefail
: "${RUNS:?set RUNS to the run folders, e.g. RUNS=\"runs/thesis-erl runs/thesis-rl-only\"}"
erl2d=${ERL2D:-build/src/cli/erl2d}
read -r -a runs <<<"$RUNS"
report=${REPORT:-}  # empty: erl2d report's default, the first run folder

echo "=== $(date -Is) job ${SLURM_JOB_ID} on $(hostname): report of ${runs[*]} into ${report:-${runs[0]}}"
# shellcheck disable=SC2086  # ${report:+...} is no argument or two
"$erl2d" report "${runs[@]}" ${report:+-o "$report"}
echo "=== $(date -Is) report written to ${report:-${runs[0]}}/report.md"
rc=0
if [ -n "${GOLDEN:-}" ]; then
  for run in "${runs[@]}"; do "$erl2d" verify "$run" --golden "$GOLDEN" || rc=1; done
  [ "$rc" = 0 ] && echo "=== every trial identical to its golden in $GOLDEN" \
                || echo "=== NOT every trial is identical to its golden in $GOLDEN (above)"
fi
exit "$rc"
