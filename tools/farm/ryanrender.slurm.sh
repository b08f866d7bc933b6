#!/usr/bin/env bash
# Slurm array job: renders a ryanrender shot in chunks of frames, one array task per chunk.
# docs/farm.md explains it. Submit from the checkout, e.g. frames 1-240 in chunks of 10:
#
#   sbatch --array=1-240:10 tools/farm/ryanrender.slurm.sh scenes/demo/shot.yaml frames/ [OPTIONS]
#
# Slurm runs one task per index 1, 11, 21, ... 231; task N renders frames N..N+9. OPTIONS (e.g. --resolution 320x180 --spp 16) go to ryanrender.
# Set RYANRENDER to the program if it is not on the nodes' PATH.
#
# Safe to resubmit: --skip-existing skips the frames that are already written, and every
# frame is written to a temporary name and renamed, so a killed task leaves no half frame.
#SBATCH --job-name=ryanrender
#SBATCH --array=1-240:10
#SBATCH --cpus-per-task=8
#SBATCH --mem=8G
#SBATCH --time=01:00:00
#SBATCH --output=ryanrender-%A_%a.log
# Requeue a task whose node failed; Slurm does not retry a task that exited non-zero.
#SBATCH --requeue
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=FIRST-LAST:CHUNK $0 SHOT OUTPUT_DIR [RYANRENDER OPTIONS...]" >&2
  exit 2
fi
shot=$1
out=$2
shift 2

# The array's index is the chunk's first frame and its step the chunk size. When the range
# is not a whole number of chunks (--array=1-245:10), set LAST_FRAME=245 so the last chunk
# stops there.
first=${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=FIRST-LAST:CHUNK}
step=${SLURM_ARRAY_TASK_STEP:-1}
last=$((first + step - 1))
if [ -n "${LAST_FRAME:-}" ] && [ "$last" -gt "$LAST_FRAME" ]; then
  last=$LAST_FRAME
fi

# Exit codes pass through: 0 done, 1 failed (worth resubmitting), 2 bad input (fix the job).
exec "${RYANRENDER:-ryanrender}" "$shot" -o "$out" --frames "$first-$last" --skip-existing \
  --threads "${SLURM_CPUS_PER_TASK:-0}" "$@"
