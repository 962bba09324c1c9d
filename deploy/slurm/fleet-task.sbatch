#!/bin/bash
# One task of the fleet's job array (submit.sh): validate and bench on the task's GPU, every
# result into the results store. Slurm gives the task one GPU through GRES (--gres=gpu:1) and
# names it in SLURM_JOB_GPUS: the node's GPU index, in gres.conf's order. That index becomes
# pbrcheck's `--gpu-device N` (the EGL device of `pbrcheck devices`), or, where the node's EGL
# devices are ordered otherwise, the index-th entry of PBRCHECK_GPU_MAP (entries separated by ';',
# e.g. "--gpu-device 1;--gpu-device 0"). Where the fleet's members are configurations rather than
# devices (the two drivers of one machine), PBRCHECK_TASK_ARGS gives task T its options, the T-th
# entry ("--driver llvmpipe;--driver zink"): a task that runs again keeps them, whichever GPU it
# gets. With PBRCHECK_SHARDS=S (default 1) each member's run is cut into S shards (validate
# --shard, bench --shard), one task each: task T runs shard T % S + 1 of member T / S, and the
# report merges each member's shards from the store. docs/FLEET.md.
#
# Environment: PBRCHECK_STORE (the store's URL; a PostgreSQL password belongs in PGPASSWORD or
# ~/.pgpass), PBRCHECK_OUT (a folder on shared storage), optional PBRCHECK (the binary, default
# pbrcheck on the PATH), PBRCHECK_GPU_MAP or PBRCHECK_TASK_ARGS, PBRCHECK_SHARDS,
# PBRCHECK_VALIDATE_ARGS, PBRCHECK_BENCH_ARGS.
#SBATCH --job-name=pbrcheck-fleet
#SBATCH --gres=gpu:1
set -euo pipefail
: "${PBRCHECK_STORE:?the URL of the results store}" "${PBRCHECK_OUT:?a folder for the files of the runs}"
pbrcheck=${PBRCHECK:-pbrcheck}
task=${SLURM_ARRAY_TASK_ID:-0}
shards=${PBRCHECK_SHARDS:-1}
member=$((task / shards))
shard="$((task % shards + 1))/${shards}"
run="${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-local}}.${member}"
gpu=${SLURM_JOB_GPUS:-${task}}
gpu=${gpu%%,*}  # one GPU per task: the first where Slurm gave more
# The i-th of ';'-separated entries of a map, or exit 2 naming it.
entry() {
  local name=$1 list=$2 i=$3
  IFS=';' read -r -a map <<< "$list"
  if (( i >= ${#map[@]} )); then
    echo "fleet-task: $name has no entry $i ($list)" >&2
    exit 2
  fi
  read -r -a device <<< "${map[$i]}"
}
if [[ -n "${PBRCHECK_TASK_ARGS:-}" ]]; then
  entry PBRCHECK_TASK_ARGS "$PBRCHECK_TASK_ARGS" "$member"  # the fleet is configurations
elif [[ -n "${PBRCHECK_GPU_MAP:-}" ]]; then
  entry PBRCHECK_GPU_MAP "$PBRCHECK_GPU_MAP" "$gpu"  # by the GPU Slurm gave the task
else
  device=(--gpu-device "$gpu")
fi
read -r -a validate_args <<< "${PBRCHECK_VALIDATE_ARGS:-}"
read -r -a bench_args <<< "${PBRCHECK_BENCH_ARGS:---quick}"
sharding=()
files="$PBRCHECK_OUT/$run"
if (( shards > 1 )); then
  sharding=(--shard "$shard")
  files="$files.shard$((task % shards + 1))"
fi
echo "fleet-task: run $run, task $task (shard $shard) on GPU $gpu: ${device[*]}"
# A shard's stored run is RUN_ID:KofN (the report puts them back together).
"$pbrcheck" validate "${device[@]}" "${validate_args[@]}" "${sharding[@]}" --quiet --out "$files" \
  --store "$PBRCHECK_STORE" --run-id "$run.validate"
"$pbrcheck" bench "${device[@]}" "${bench_args[@]}" "${sharding[@]}" --out "$files.bench.json" \
  --store "$PBRCHECK_STORE" --run-id "$run.bench"
