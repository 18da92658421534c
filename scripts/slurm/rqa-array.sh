#!/usr/bin/env bash
# One part of an exact `roadchaos rqa` per Slurm array task (a band of the matrix's columns).
# Copy it, set the #SBATCH lines for your cluster, and submit one array index per part:
#
#   sbatch --array=0-31 rqa-array.sh 32 parts series.csv --column 2 --dim 3 --delay 6 --eps 1.2
#   sbatch --dependency=afterok:<that job id> rqa-merge.sh parts result.json
#
# Arguments: the number of parts N (fixed for the analysis, whatever indexes are submitted), the
# folder for the parts (on a file system every node sees), the input, then the options of
# `roadchaos rqa` (each part resolves a threshold rule itself, unless a first job ran the same
# command with `--resolve-epsilon parts` instead of --tile: docs/cluster.md). A part is
# deterministic; resubmitting a failed index (`sbatch --array=5 rqa-array.sh 32 parts ...`)
# rewrites just that part. `ROADCHAOS` names the binary (default: `roadchaos` on the PATH).
#SBATCH --job-name=roadchaos-rqa
#SBATCH --cpus-per-task=1
set -euo pipefail
parts=${1:?the number of parts}
dir=${2:?the folder for the parts}
input=${3:?the input}
shift 3
exec "${ROADCHAOS:-roadchaos}" --jobs "${SLURM_CPUS_PER_TASK:-1}" rqa "$input" \
  --tile "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array}/$parts" --partial "$dir" "$@"
