#!/bin/sh
#SBATCH --job-name=worms
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
# One run of the experiment per array task: line SLURM_ARRAY_TASK_ID of tasks.txt.
set -eu
task=$(sed -n "${SLURM_ARRAY_TASK_ID}p" tasks.txt)
exec sh -c "$task"
