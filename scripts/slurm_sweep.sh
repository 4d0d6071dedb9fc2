#!/usr/bin/env bash
# Runs a Horde sweep as a Slurm job array: one array task per cell, all writing into one
# sweep folder on a file system every node sees; then `horde report` on that folder.
#   scripts/slurm_sweep.sh SWEEP.yaml SWEEP_DIR [sbatch options...]
# e.g. scripts/slurm_sweep.sh configs/ablations/mountain_car_lambda.yaml /shared/sweeps/lambda --partition=cpu
# It writes the manifest (horde sweep --emit) into SWEEP_DIR, submits
#   sbatch --array=0-(N-1) ... horde run-cell SWEEP_DIR/manifest.jsonl --index $SLURM_ARRAY_TASK_ID
# and a report job that runs after the whole array (--dependency=afterany). Each task indexes
# its cell in SWEEP_DIR/index.sqlite; a failed task leaves the others alone, and resubmitting
# one cell is `sbatch --array=I` with the same script. HORDE (default build/apps/horde) names
# the program; it must be reachable at the same path from every node.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 SWEEP.yaml SWEEP_DIR [sbatch options...]" >&2
  exit 2
fi
sweep_file=$1
sweep_dir=$2
shift 2
horde=$(realpath "${HORDE:-build/apps/horde}")
command -v sbatch >/dev/null || { echo "$0: sbatch not found (is Slurm installed?)" >&2; exit 2; }

"$horde" sweep "$sweep_file" --out "$sweep_dir" --emit "$sweep_dir/manifest.jsonl"
manifest=$(realpath "$sweep_dir/manifest.jsonl")
cells=$(wc -l < "$manifest")
mkdir -p "$sweep_dir/slurm"

array_job=$(sbatch --parsable --job-name=horde-sweep --array="0-$((cells - 1))" \
  --output="$sweep_dir/slurm/%A_%a.out" --cpus-per-task=1 "$@" \
  --wrap="\"$horde\" run-cell \"$manifest\" --index \$SLURM_ARRAY_TASK_ID")
report_job=$(sbatch --parsable --job-name=horde-report --dependency="afterany:$array_job" \
  --output="$sweep_dir/slurm/report.out" "$@" --wrap="\"$horde\" report \"$(realpath "$sweep_dir")\"")
echo "submitted $cells cells as array job $array_job; report job $report_job writes $sweep_dir/report.md"
