#!/bin/bash
# erl2d on Slurm: a job array, one trial per array task (docs/cluster.md).
#
#   CONFIG=configs/thesis-erl.toml sbatch --array=0-19 tools/slurm/array.sbatch
#
# or, with the report job that runs after every task succeeded, tools/slurm/submit-thesis.
# Submit from the repository root: relative paths below are taken from the folder sbatch ran in.
#
# Array task K runs trial K (the K-th seed of the config's seed list) into OUT/trial_KK. All
# tasks share one run folder: each records its trial in OUT/run.json under a lock, so the
# folder ends up planning every trial of the array, and `erl2d report OUT` / `erl2d verify OUT`
# read it as one run. Results do not depend on the node, the thread count or how often a task
# was stopped and requeued: every trial is bit-reproducible.
#
# Settings (environment variables; sbatch passes the submitting shell's environment on):
#   CONFIG      the experiment config (required), e.g. configs/thesis-erl.toml
#   OUT         the run folder (default runs/<config name>, as `erl2d run` chooses)
#   ERL2D       the erl2d executable (default build/src/cli/erl2d)
#   THREADS     worker threads per trial (default: the CPUs Slurm gave the task)
#   ERL2D_ARGS  more arguments for `erl2d run`, e.g. "--stop-after-seconds 3000"
#
# Stopping and requeueing. A trial snapshots after every generation (and, if the config asks,
# every few episodes). erl2d stops cleanly on one SIGTERM: it finishes the current episodes,
# writes the snapshots and exits 75 ("stopped, resumable"). Every run of a task is
# `erl2d run --resume`: it continues a trial folder holding a snapshot, starts the trial
# otherwise, and returns at once for a trial already complete. How a task gets stopped:
#   - its time limit: Slurm sends SIGUSR1 to this script 120 s before the limit
#     (--signal=B:USR1@120, below); the script passes it on to erl2d as SIGTERM and, when
#     erl2d exits 75, requeues its own task (`scontrol requeue`). The same when erl2d stops
#     itself with exit 75 (ERL2D_ARGS="--stop-after-seconds S").
#   - `scontrol requeue`, or preemption with PreemptMode=REQUEUE: Slurm sends SIGTERM to every
#     process of the job, erl2d included (SIGKILL follows KillWait seconds later, 30 s by
#     default), erl2d snapshots and exits 75, and Slurm requeues the task itself.
#   - scancel (or preemption with PreemptMode=CANCEL): the same signals; erl2d snapshots, the
#     task stays cancelled. Resubmit the task later (same CONFIG and OUT) and it continues.
#   - a crash, node failure or SIGKILL: the work since the last snapshot is lost; a requeued
#     task (Slurm requeues on node failure when the job is --requeue) resumes from that snapshot.
# Why USR1 and not B:TERM: erl2d takes a second stop signal as "stop now, without a snapshot".
# With B:TERM the script could not tell Slurm's warning (sent to the script only, to be passed
# on) from scancel/requeue/preemption (sent to erl2d too, where passing it on would be a second
# signal), so the warning comes as USR1 and the script ignores TERM.
# A requeued job waits for the cluster's credential lifetime (AuthInfo cred_expire, 120 s by
# default) before it may start again.
#
#SBATCH --job-name=erl2d
#SBATCH --array=0-19
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
# One thesis trial: about 4-7 minutes on 2 threads, 6-14 on 1 (docs/cluster.md); a stop or the
# time limit only costs the episode in flight.
#SBATCH --time=00:30:00
#SBATCH --requeue
#SBATCH --signal=B:USR1@120
# Append: a requeued task's log keeps the earlier runs (%A: array job id, %a: task id).
#SBATCH --open-mode=append
#SBATCH --output=slurm-%x-%A_%a.out

set -uo pipefail
: "${CONFIG:?set CONFIG to the experiment config, e.g. CONFIG=configs/thesis-erl.toml sbatch ...}"
trial=${SLURM_ARRAY_TASK_ID:?submit this script as a job array: sbatch --array=0-19 ...}
erl2d=${ERL2D:-build/src/cli/erl2d}
out=${OUT:-runs/$(basename "$CONFIG" .toml)}
threads=${THREADS:-${SLURM_CPUS_PER_TASK:-1}}

echo "=== $(date -Is) job ${SLURM_JOB_ID} (array ${SLURM_ARRAY_JOB_ID}_${trial}), run $((${SLURM_RESTART_COUNT:-0} + 1)) on $(hostname): trial $trial of $CONFIG into $out, $threads thread(s)"

pid=""
trapped=0
slurm_stop=0
on_warning() { trapped=1; echo "=== $(date -Is) time limit near: asking erl2d to stop"; [ -n "$pid" ] && kill -TERM "$pid" 2>/dev/null; }
# scancel, `scontrol requeue`, preemption: Slurm signals erl2d itself; wait for its snapshot.
on_term() { trapped=1; slurm_stop=1; }
trap on_warning USR1
trap on_term TERM INT

# In the background, so that the traps run at once instead of after erl2d ends.
# shellcheck disable=SC2086  # ERL2D_ARGS is a list of words
"$erl2d" run "$CONFIG" --trials "$trial" --threads "$threads" --out "$out" --resume ${ERL2D_ARGS:-} &
pid=$!
rc=0
while :; do
  trapped=0
  wait "$pid"
  status=$?
  [ "$status" -eq 127 ] && break  # the previous wait had collected erl2d's exit status
  rc=$status
  [ "$trapped" = 1 ] || break     # erl2d ended; otherwise a trap interrupted the wait: wait again
done

case $rc in
  0) echo "=== $(date -Is) trial $trial complete" ;;
  75)
    if [ "$slurm_stop" = 1 ]; then
      # Stopped by Slurm: a cancel must stay a cancel, and a requeue or preemption requeues the
      # task without help (a requeue from here would even revive a cancelled task).
      echo "=== $(date -Is) trial $trial stopped by Slurm with its snapshot written (exit 75): not requeueing"
      exit 75
    fi
    echo "=== $(date -Is) trial $trial stopped with its snapshot written (exit 75): requeueing the task"
    # This task only: a bare job id that equals the array's id would requeue every task.
    if scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"; then exit 0; fi
    exit 75 ;;
  *) echo "=== $(date -Is) trial $trial failed: erl2d exit code $rc" ;;
esac
exit "$rc"
