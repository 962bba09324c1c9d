#!/bin/bash
# Submits the fleet: a job array of N members (GPUs or configurations) times PBRCHECK_SHARDS shards
# (default 1), one task and one GPU each (fleet-task.sbatch), and the report once they have all
# succeeded (fleet-report.sbatch, --dependency=afterok). Prints the two job ids.
#   PBRCHECK_STORE=postgresql://pbrcheck@db:5432/results PBRCHECK_OUT=/shared/fleet \
#     deploy/slurm/submit.sh N [sbatch options for both jobs, e.g. --partition=gpu]
# The environment (PBRCHECK_*, PGPASSWORD) travels with the jobs (sbatch's default --export=ALL).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
members=${1:?the number of members (GPUs or configurations)}
shift
tasks=$((members * ${PBRCHECK_SHARDS:-1}))
: "${PBRCHECK_STORE:?}" "${PBRCHECK_OUT:?}"
mkdir -p "$PBRCHECK_OUT"
# --requeue: a task that fails with its node, or that `scontrol requeue JOB_T` stops, runs again
# under the same job id, so its runs in the store are replaced, not doubled; its log keeps both.
array=$(sbatch --parsable "$@" --array="0-$((tasks - 1))" --requeue --open-mode=append \
  --output="$PBRCHECK_OUT/task-%a.log" "$here/fleet-task.sbatch")
array=${array%%;*}  # "id;cluster" on a federation
report=$(FLEET_JOB=$array sbatch --parsable "$@" --dependency="afterok:$array" \
  --output="$PBRCHECK_OUT/report.log" "$here/fleet-report.sbatch")
echo "$array ${report%%;*}"
