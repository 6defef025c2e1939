#!/bin/bash
# A Slurm job array for `duet bench run` (docs/results.md, "Running on a cluster"):
# task i of k runs shard i/k of a figure's grid into a shared directory; re-submitting
# the same array resumes (rows present are skipped), and `duet bench merge` joins the
# shards when every task has ended.
#
#   sbatch --array=1-32 bench/bench_slurm.sh 7 /shared/duet-results
#   # afterwards:
#   duet bench merge /shared/duet-results --out /shared/duet-results/fig7.merged.csv
#   duet bench plot /shared/duet-results
#
# One core per task: every run is single-threaded. The time per task is the number of
# runs of the shard times the time limit at worst (300 s by the paper's protocol);
# docs/results.md gives the CPU hours per figure to divide by the array size.
#SBATCH --job-name=duet-bench
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=24:00:00
#SBATCH --output=duet-bench-%A_%a.log
set -euo pipefail
FIGURE=${1:?figure (5, 7, 8, 9 or 10)}
OUT=${2:?output directory (shared by all tasks)}
shift 2
DUET=${DUET:-duet}
: "${SLURM_ARRAY_TASK_ID:?run under sbatch --array=1-K}"
: "${SLURM_ARRAY_TASK_COUNT:?run under sbatch --array=1-K}"
exec "$DUET" bench run --figure "$FIGURE" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "$OUT" "$@"
