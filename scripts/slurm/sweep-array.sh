#!/usr/bin/env bash
# One tile of a `roadchaos sweep` per Slurm array task. Copy it, set the #SBATCH lines for your
# cluster, and submit with one array index per tile:
#
#   sbatch --array=0-15 sweep-array.sh 16 sweep-out --omega 1:2:40 --a 0.001:0.5:40 --time 1000
#   sbatch --dependency=afterok:<that job id> merge.sh 16 sweep-out
#
# Arguments: the number of tiles N (fixed for the whole sweep, whatever indexes are submitted),
# the output folder (on a file system every node sees), then the options of `roadchaos sweep`.
# A tile that finished is skipped on a rerun, so resubmitting the failed indexes
# (`sbatch --array=3,7 sweep-array.sh 16 sweep-out ...`) completes the sweep; the tiles are
# deterministic, so the merged table is the same whichever node ran which tile.
# `ROADCHAOS` names the binary (default: `roadchaos` on the PATH).
#SBATCH --job-name=roadchaos-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail
tiles=${1:?the number of tiles}
out=${2:?the output folder}
shift 2
exec "${ROADCHAOS:-roadchaos}" --jobs "${SLURM_CPUS_PER_TASK:-1}" sweep --out "$out" \
  --tile "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array}/$tiles" "$@"
