#!/bin/bash
# The fleet's report, after every task of the array has succeeded (submit.sh submits it with
# --dependency=afterok): the store's runs of that array, one column per GPU and driver.
# Environment: PBRCHECK_STORE, PBRCHECK_OUT, FLEET_JOB (the array's job id), optional PBRCHECK.
#SBATCH --job-name=pbrcheck-report
set -euo pipefail
: "${PBRCHECK_STORE:?}" "${PBRCHECK_OUT:?}" "${FLEET_JOB:?the id of the job array}"
"${PBRCHECK:-pbrcheck}" report --store "$PBRCHECK_STORE" --select "run_id~^${FLEET_JOB}\\." \
  -o "$PBRCHECK_OUT/report"
