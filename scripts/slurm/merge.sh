#!/usr/bin/env bash
# Joins the tiles of a sweep once every array task is done: submit it with
# `--dependency=afterok:<the array's job id>` (see sweep-array.sh). `sweep-merge` checks that
# every tile 0..N is there once, whole, with the same settings, and refuses otherwise.
#SBATCH --job-name=roadchaos-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
tiles=${1:?the number of tiles}
out=${2:?the output folder}
shift 2
exec "${ROADCHAOS:-roadchaos}" sweep-merge "$out" "$tiles" "$@"
