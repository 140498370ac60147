#!/usr/bin/env bash
# A seed-explorer sweep as a Slurm job array: task K of N runs shard K/N of
# the plan on the cores Slurm gave it and writes sweep-part-K.csv; merge the
# parts when the array is done (docs/fabrication.md):
#
#   sbatch --array=1-32 docs/sweep-slurm.sh plan.json
#   wiremesh-cli sweep merge sweep-part-*.csv -o results.csv
#
#SBATCH --job-name=wiremesh-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=sweep-%A_%a.log
set -euo pipefail
plan=${1:?usage: sbatch --array=1-N sweep-slurm.sh plan.json}
shards=${SLURM_ARRAY_TASK_COUNT:?run as a job array (sbatch --array=1-N)}
shard=$(( SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1 ))
exec wiremesh-cli sweep "$plan" --shard "$shard/$shards" --threads "${SLURM_CPUS_PER_TASK:-1}" -o "sweep-part-$shard.csv"
