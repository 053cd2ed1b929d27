#!/bin/bash
# A flight rendered by a Slurm job array: array task I renders `skyrender render SCENE --shard I/N
# --resume` into one output folder (frames have distinct names; each shard logs to its own
# fps.shard-I-of-N.csv and run.shard-I-of-N.json), so that a task submitted again, or requeued,
# renders only the frames still missing.
#
#   sbatch --array=0-15 scripts/slurm/flight.sbatch SCENE OUT_DIR 16 [render options...]
#   sbatch --array=3    scripts/slurm/flight.sbatch SCENE OUT_DIR 16    # task 3 again, alone
#
# N (the third argument) is the flight's shard count, whatever tasks this submission holds: a
# resubmitted part of the array keeps the shard count of the whole. SKYRENDER in the environment
# names the executable (default: skyrender on PATH). The #SBATCH lines are defaults that options on
# the sbatch command line override. Near the time limit Slurm sends USR1 to this script, which
# passes SIGTERM on to skyrender (it finishes the frame it is on and exits 143) and requeues the
# task, which then resumes; a task cancelled with scancel is not requeued. Tested on a one-node
# cluster by tests/farm/slurm_test.sh (docs/pipeline.md, "Slurm job array").
#SBATCH --job-name=skyrender-flight
#SBATCH --array=0-15
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --signal=B:USR1@120          # USR1 to this script 2 min before the time limit
#SBATCH --requeue
#SBATCH --output=skyrender-%A_%a.log
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=TASKS flight.sbatch SCENE OUT_DIR N [render options...]" >&2
  exit 2
fi
scene=$1 out=$2 shards=$3
shift 3
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (submit with sbatch --array)}
if ! [[ $shards =~ ^[1-9][0-9]*$ ]] || [ "$task" -ge "$shards" ]; then
  echo "flight.sbatch: array task $task is not one of $shards shards (N must exceed every task id)" >&2
  exit 2
fi
threads=${SLURM_CPUS_PER_TASK:-1}

# skyrender runs in the batch step itself (one process per task; srun would answer a SIGTERM by
# killing its step, not by passing it on). USR1 (the time limit is near) and TERM (scancel, the
# limit itself) are passed on to skyrender as SIGTERM: it finishes the frame it is on, writes its
# logs and exits 143, while this script waits for it.
near_limit=0
pid=
stop() { if [ -n "$pid" ]; then kill -TERM "$pid" 2>/dev/null || true; fi; }
trap 'near_limit=1; stop' USR1
trap stop TERM
"${SKYRENDER:-skyrender}" render "$scene" --shard "$task/$shards" --threads "$threads" \
  --out "$out" --resume "$@" &
pid=$!
# wait returns early when a trapped signal arrives: wait again until skyrender has exited.
while kill -0 "$pid" 2>/dev/null; do wait "$pid" 2>/dev/null || true; done
code=0
wait "$pid" || code=$?
# 143: skyrender stopped on SIGTERM after a complete frame. Requeued, the task resumes after it.
if [ "$near_limit" -eq 1 ] && [ "$code" -eq 143 ]; then
  scontrol requeue "${SLURM_ARRAY_JOB_ID}_${task}"
fi
exit "$code"
