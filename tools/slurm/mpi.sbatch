#!/bin/bash
# erl2d on Slurm: one MPI job over several nodes runs many trials at once (docs/cluster.md).
#
#   CONFIG=configs/thesis-erl.toml TRIALS=0-19 sbatch --nodes=4 tools/slurm/mpi.sbatch
#
# Submit from the repository root: relative paths are taken from the folder sbatch ran in.
# srun starts one erl2d rank per task (--mpi=pmix: Slurm's PMIx plugin, which Debian's OpenMPI
# 4.1.4 talks to; `srun --mpi=list` shows a cluster's plugins). Rank 0 runs the trials and hands
# the evaluations of every running trial to the other ranks, each evaluating with THREADS
# threads; the results are the same bits as a run on one machine, for any number of ranks and
# threads. A job array (tools/slurm/array.sbatch) needs no MPI and survives a lost node; this
# job spreads the trials wider but ends when any rank is lost (rank 0 then writes the snapshots
# and exits 1; resubmit, or let Slurm requeue it, and it continues).
#
# Settings (environment variables; sbatch passes the submitting shell's environment on):
#   CONFIG      the experiment config (required), e.g. configs/thesis-erl.toml
#   TRIALS      the trials (default 0-19)
#   OUT         the run folder (default runs/<config name>)
#   ERL2D       the erl2d executable, built with MPI (default build/src/cli/erl2d)
#   THREADS     evaluation threads per rank (default: the CPUs Slurm gave each task)
#   ERL2D_ARGS  more arguments for erl2d, e.g. "--stop-after-seconds 3000"
#
# Stopping and requeueing: Slurm sends SIGTERM to every rank 120 s before the time limit
# (--signal=TERM@120: the tasks of the srun step, not this script), and on scancel, `scontrol
# requeue` and preemption. erl2d finishes the episodes in flight, writes the snapshots and exits
# 75; after the time-limit signal (or erl2d's own --stop-after-seconds) this script requeues the
# job, after Slurm's own stops it leaves the job to Slurm (a cancel stays a cancel). Every run
# after the first (OUT/run.json exists) is `erl2d resume OUT --mpi`: it continues every planned
# trial from its snapshot and starts those that never started. A requeued job waits for the
# cluster's credential lifetime (AuthInfo cred_expire, 120 s by default) before it starts again.
# mpirun inside the allocation works too (OpenMPI starts its daemons through Slurm), but srun
# signals the ranks directly; srun is the path tools/slurm/local-slurm-test runs.
#
#SBATCH --job-name=erl2d-mpi
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
# 20 thesis trials on 4 nodes x 16 cores: see docs/cluster.md for the expected time.
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --signal=TERM@120
#SBATCH --open-mode=append
#SBATCH --output=slurm-%x-%j.out

set -uo pipefail
: "${CONFIG:?set CONFIG to the experiment config, e.g. CONFIG=configs/thesis-erl.toml sbatch ...}"
erl2d=${ERL2D:-build/src/cli/erl2d}
trials=${TRIALS:-0-19}
out=${OUT:-runs/$(basename "$CONFIG" .toml)}
threads=${THREADS:-${SLURM_CPUS_PER_TASK:-1}}

if [ -f "$out/run.json" ]; then
  args=(resume "$out" --mpi --threads "$threads")
else
  args=(run "$CONFIG" --trials "$trials" --mpi --threads "$threads" --out "$out")
fi
echo "=== $(date -Is) job ${SLURM_JOB_ID}, run $((${SLURM_RESTART_COUNT:-0} + 1)), ${SLURM_NTASKS} rank(s) on ${SLURM_JOB_NODELIST}: erl2d ${args[*]} ${ERL2D_ARGS:-}"

trapped=0
slurm_stop=0
# This script gets SIGTERM only from scancel, `scontrol requeue` or preemption (Slurm signals the
# ranks itself); srun then stops too, and the script waits for the ranks' snapshots.
on_term() { trapped=1; slurm_stop=1; }
trap on_term TERM INT
# shellcheck disable=SC2086  # ERL2D_ARGS is a list of words
srun --mpi=pmix "$erl2d" "${args[@]}" ${ERL2D_ARGS:-} &
pid=$!
rc=0
while :; do
  trapped=0
  wait "$pid"
  status=$?
  [ "$status" -eq 127 ] && break  # the previous wait had collected srun's exit status
  rc=$status
  [ "$trapped" = 1 ] || break     # srun ended; otherwise a trap interrupted the wait: wait again
done

case $rc in
  0) echo "=== $(date -Is) every trial complete" ;;
  75)
    if [ "$slurm_stop" = 1 ]; then
      echo "=== $(date -Is) stopped by Slurm with the snapshots written (exit 75): not requeueing"
      exit 75
    fi
    echo "=== $(date -Is) stopped with the snapshots written (exit 75): requeueing the job"
    if scontrol requeue "$SLURM_JOB_ID"; then exit 0; fi
    exit 75 ;;
  *) echo "=== $(date -Is) erl2d failed: srun exit code $rc (the highest of the ranks')" ;;
esac
exit "$rc"
