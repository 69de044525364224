#!/usr/bin/env bash
# One shard of a SeaSweep sweep as a Slurm job-array task, or (with SEASWEEP_SECTIONS=1) the job that
# solves every hull's section table once into OUTDIR/sections/, or (with SEASWEEP_MERGE=N) the merge
# of the N shards. scripts/slurm/submit submits all three, with absolute paths; by hand:
#   sbatch --export=ALL,SEASWEEP_SECTIONS=1 scripts/slurm/sweep-array.sbatch /abs/CONFIG /abs/OUTDIR
#   sbatch --array=1-3 --signal=B:USR1@300 --dependency=afterany:<sections job id> \
#          --export=ALL,SEASWEEP_SECTIONS_CACHE=/abs/OUTDIR/sections scripts/slurm/sweep-array.sbatch /abs/CONFIG /abs/OUTDIR
#   sbatch --dependency=afterany:<array job id> --export=ALL,SEASWEEP_MERGE=3,SEASWEEP_ARRAY_JOB=<array job id> \
#          scripts/slurm/sweep-array.sbatch /abs/CONFIG /abs/OUTDIR
# The merge lists every shard's failed conditions and merges when every condition is done in one
# shard; while a task of SEASWEEP_ARRAY_JOB is still queued it requeues itself instead.
# Task k of N (array index k - SLURM_ARRAY_TASK_MIN + 1) writes OUTDIR/shard-k-of-N.h5, always with
# `--resume` and `--shard k/N`: a task that is requeued or resubmitted continues where it stopped,
# and the first run starts the store (seasweep starts a new store when `--resume` finds none).
# On USR1 (sent by --signal=B:USR1@S before the time limit) the sweep is stopped with SIGTERM, which
# commits what is in flight, and the task requeues itself, at most SEASWEEP_MAX_REQUEUES times
# (default 20).
#SBATCH --job-name=seasweep
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
config="${1:?usage: sweep-array.sbatch CONFIG OUTDIR}"
outdir="${2:?usage: sweep-array.sbatch CONFIG OUTDIR}"
seasweep="${SEASWEEP_BIN:-seasweep}"
mkdir -p "$outdir"

if [ -n "${SEASWEEP_SECTIONS:-}" ]; then
  exec "$seasweep" sections "$config" --cache "$outdir/sections" --threads "${SLURM_CPUS_PER_TASK:-1}"
fi

if [ -n "${SEASWEEP_MERGE:-}" ]; then
  n="$SEASWEEP_MERGE"
  # afterany can be satisfied while a requeued task waits to run again: then check again later
  # (Slurm holds a requeued job for about two minutes) rather than merge an unfinished shard.
  if [ -n "${SEASWEEP_ARRAY_JOB:-}" ]; then
    queued=$(squeue -h -j "$SEASWEEP_ARRAY_JOB" -o "%i %T" 2>/dev/null | tr '\n' ' ' || true)
    if [ -n "$queued" ]; then
      echo "merge: shard tasks still queued ($queued); requeueing the merge job to check again"
      scontrol requeue "$SLURM_JOB_ID"
      exit 0
    fi
  fi
  shards=()
  missing=()
  for k in $(seq 1 "$n"); do
    f="$outdir/shard-$k-of-$n.h5"
    if [ -f "$f" ]; then shards+=("$f"); else missing+=("shard-$k-of-$n.h5"); fi
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "merge: no store for ${missing[*]} in $outdir: the task did not start or was cancelled (see its log," >&2
    echo "and sections.log for the section tables it reads)." >&2
    echo "Resubmit with the same scripts/slurm/submit command: finished shards have nothing left to compute." >&2
    exit 1
  fi
  # Every shard's failed conditions, from the shard logs (each run of a requeued task appends its own).
  for k in $(seq 1 "$n"); do
    log="$outdir/shard-$k-of-$n.log"
    [ -f "$log" ] || continue
    failures=$(awk '/^failed conditions, grouped by reason:/ {on = 1; next} on && /^  / {print; next} {on = 0}' "$log")
    [ -z "$failures" ] || printf 'shard %s/%s: failed conditions, grouped by reason:\n%s\n' "$k" "$n" "$failures"
  done
  # merge checks that every condition is done in exactly one shard: an unfinished shard (time limit
  # without requeue, scancel) is named there, and nothing is written.
  if ! "$seasweep" merge "${shards[@]}" --out "$outdir/merged.h5" --overwrite; then
    echo "merge: not merged. If a shard is unfinished, resubmit with the same scripts/slurm/submit command:" >&2
    echo "every task resumes its shard, finished ones have nothing left to compute, and the merge runs again." >&2
    exit 1
  fi
  exec "$seasweep" inspect "$outdir/merged.h5"
fi

: "${SLURM_ARRAY_TASK_ID:?run this script as a job array (sbatch --array=1-N)}"
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n="${SLURM_ARRAY_TASK_COUNT:?run this script as a job array (sbatch --array=1-N)}"
store="$outdir/shard-$k-of-$n.h5"
echo "shard $k/$n -> $store (run $((${SLURM_RESTART_COUNT:-0} + 1)), job ${SLURM_JOB_ID:-?})"

child=""
requeue() {
  echo "shard $k/$n: the time limit is near; stopping the sweep and requeueing the task" >&2
  [ -n "$child" ] && kill -TERM "$child" 2>/dev/null || true
  [ -n "$child" ] && wait "$child" || true
  if [ "${SLURM_RESTART_COUNT:-0}" -ge "${SEASWEEP_MAX_REQUEUES:-20}" ]; then
    echo "shard $k/$n: requeued ${SLURM_RESTART_COUNT} times already; not again (SEASWEEP_MAX_REQUEUES)" >&2
    exit 1
  fi
  scontrol requeue "$SLURM_JOB_ID"
  exit 0
}
trap requeue USR1
# The shared section tables of the first job, when submit made one (otherwise every shard solves them).
cache=()
[ -n "${SEASWEEP_SECTIONS_CACHE:-}" ] && cache=(--sections-cache "$SEASWEEP_SECTIONS_CACHE")
# In the background so that the shell can take USR1 while the sweep runs; -v logs the time spent on
# the section tables.
"$seasweep" sweep "$config" --out "$store" --resume --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" "${cache[@]}" -v &
child=$!
status=0
wait "$child" || status=$?
# wait returns early (status > 128) when a trapped signal arrives; the trap then exits itself.
exit "$status"
