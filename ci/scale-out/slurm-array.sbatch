#!/bin/bash
# One certification on a Slurm cluster as an array job, one task per shard (docs/scale-out.md).
# From the folder holding the model, URDF and gains (on the cluster's shared file system):
#
#   fbverify plan-shards my-gains.yaml --shards 50 --pieces 200 --max-boxes 2000000 --out shards/jobs
#   mkdir -p shards/parts shards/logs
#   id=$(sbatch --parsable --array=0-49 slurm-array.sbatch)
#   sbatch --dependency=afterok:$id --wrap \
#     "fbverify merge shards/parts/*.part.json --cert my.cert.json --report my.html && fbverify check my.cert.json"
#
# --array must list the shards plan-shards wrote (0 to SHARDS-1). A failed task can be resubmitted
# alone (sbatch --array=17 slurm-array.sbatch): a shard gives the same part wherever it runs.
#SBATCH --job-name=fbverify-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=02:00:00
#SBATCH --output=shards/logs/shard-%a.out
set -euo pipefail
shard=shards/jobs/shard-${SLURM_ARRAY_TASK_ID}.json
fbverify run-shard "$shard" --out "shards/parts/shard-${SLURM_ARRAY_TASK_ID}.part.json" --threads "${SLURM_CPUS_PER_TASK}"
