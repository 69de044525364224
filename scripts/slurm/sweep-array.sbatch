#!/usr/bin/env bash
# One shard of a SeaSweep sweep as a Slurm job-array task, or (with SEASWEEP_MERGE=1) the merge
# of all shards. Submit both with scripts/slurm/submit, or by hand:
#   sbatch --array=0-2 scripts/slurm/sweep-array.sbatch CONFIG OUTDIR
#   sbatch --dependency=afterok:<array job id> --export=ALL,SEASWEEP_MERGE=1 \
#          scripts/slurm/sweep-array.sbatch CONFIG OUTDIR
# Each task writes OUTDIR/shard-K.h5 with `--resume`, so a requeued or restarted task continues
# where it stopped; `seasweep` reads its shard from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT.
#SBATCH --job-name=seasweep
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --output=seasweep-%A_%a.log
set -euo pipefail
config="${1:?usage: sweep-array.sbatch CONFIG OUTDIR}"
outdir="${2:?usage: sweep-array.sbatch CONFIG OUTDIR}"
seasweep="${SEASWEEP_BIN:-seasweep}"
mkdir -p "$outdir"

if [ "${SEASWEEP_MERGE:-0}" = 1 ]; then
  shopt -s nullglob
  shards=("$outdir"/shard-*.h5)
  [ ${#shards[@]} -gt 0 ] || { echo "no shard stores in $outdir" >&2; exit 1; }
  exec "$seasweep" merge "${shards[@]}" --out "$outdir/merged.h5" --overwrite
fi

: "${SLURM_ARRAY_TASK_ID:?run this script as a job array (sbatch --array=0-N)}"
exec "$seasweep" sweep "$config" --out "$outdir/shard-${SLURM_ARRAY_TASK_ID}.h5" --resume \
  --threads "${SLURM_CPUS_PER_TASK:-1}"
