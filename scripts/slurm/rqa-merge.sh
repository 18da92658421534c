#!/usr/bin/env bash
# Merges the parts of a split RQA once every array task is done (see rqa-array.sh): submit it
# with `--dependency=afterok:<the array's job id>`. `rqa-merge` checks that the parts 0..N are
# all there, once each, from the same settings and the same input (path, size and SHA-256), and
# writes what the single run prints, byte for byte.
#SBATCH --job-name=roadchaos-rqa-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
dir=${1:?the folder of the parts}
output=${2:?the result file}
shift 2
exec "${ROADCHAOS:-roadchaos}" rqa-merge "$dir" --output "$output" "$@"
