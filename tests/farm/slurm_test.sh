#!/usr/bin/env bash
# The Slurm job-array script (scripts/slurm/flight.sbatch) on a real one-node cluster started on
# localhost: munged, slurmctld and slurmd run in a temporary folder with their own config, ports and
# key (no systemd, nothing of the machine's /etc/slurm or /etc/munge is used or changed).
#   1. a 24-frame flight (1280x720, thesis) submitted as an array of 4 tasks gives exactly the bytes
#      of one `skyrender render` of the same flight;
#   2. in a second array, a task cancelled (scancel) while it renders leaves only complete frames,
#      and submitted again alone (the job script always passes --resume) renders only its missing
#      frames; a task warned of its time limit (USR1 to its batch script, as --signal=B:USR1@120
#      sends it) requeues itself and resumes; all frames are the bytes of the one run again.
# Usage: slurm_test.sh SKYRENDER. Installs slurm-wlm and munge from apt when missing
# (scripts/install-deps.sh). Exit 0 pass, 1 fail, 77 skip (ctest SKIP_RETURN_CODE), with the
# reason on stderr: not root and no passwordless sudo, the packages cannot be installed, or the
# daemons do not start on this machine. Every daemon it starts is stopped on exit.
set -euo pipefail

skip() { echo "SKIP: $*" >&2; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
say() { echo "slurm_test: $*"; }

[ $# -eq 1 ] || { echo "usage: slurm_test.sh SKYRENDER" >&2; exit 2; }
skyrender=$(realpath "$1")
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
job_script=$root/scripts/slurm/flight.sbatch
[ -x "$skyrender" ] || fail "$skyrender is not an executable"

# slurmd starts job steps as the submitting user and munged's key must belong to the daemons' user:
# the cluster runs as root.
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    exec sudo -n bash "$0" "$skyrender"
  fi
  skip "the Slurm daemons need root: running as $(id -un) without passwordless sudo"
fi
for c in munged slurmctld slurmd sbatch squeue scontrol scancel; do
  if ! command -v "$c" >/dev/null 2>&1; then
    say "installing slurm-wlm and munge"
    "$root/scripts/install-deps.sh" slurm-wlm munge || skip "slurm-wlm and munge could not be installed with apt"
    break
  fi
done
for c in munged slurmctld slurmd sbatch squeue scontrol scancel python3; do
  command -v "$c" >/dev/null 2>&1 || skip "$c is not available after installing slurm-wlm and munge"
done

start_s=$(date +%s)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/skyrender-slurm.XXXXXX")
chmod 700 "$tmp"
daemons=()
cleanup() {
  local code=$?
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ ${#daemons[@]} -gt 0 ]; then
    scancel --quiet --full --user="$(id -un)" 2>/dev/null
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  # Stop in reverse order of start: slurmd, slurmctld, munged.
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do kill -TERM "${daemons[i]}" 2>/dev/null; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  done
  if [ "$code" -ne 0 ] && [ "$code" -ne 77 ]; then
    for log in "$tmp"/*.log "$tmp"/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log (last lines)"; tail -n 15 "$log"; } >&2
    done
  fi
  [ -n "${KEEP_TMP:-}" ] || rm -rf "$tmp"
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# --- munged: its own key, socket, state and log in $tmp.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/logs" "$tmp/out"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 600 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/munged.log" >/dev/null 2>&1 &
daemons+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || skip "munged does not start on this machine: $(tail -n 1 "$tmp/munged.log" 2>/dev/null)"

# --- slurm.conf: one node (this host, 127.0.0.1) with the machine's CPUs, one partition; no
# accounting, no cgroups (process tracking by /proc).
node=$(hostname -s)
# The CPUs slurmd itself detects (a node configured with more is drained); config_overrides keeps
# the node up whatever it detects.
cpus=$(slurmd -C 2>/dev/null | sed -n 's/.* CPUs=\([0-9]*\).*/\1/p' | head -n 1)
[ -n "$cpus" ] && [ "$cpus" -ge 1 ] || cpus=$(nproc)
ctld_port=$(free_port)
slurmd_port=$(free_port)
cat >"$tmp/slurm.conf" <<EOF
ClusterName=skyrender-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket,cred_expire=5
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SlurmdParameters=config_overrides
KillWait=5
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf

slurmctld -D -f "$SLURM_CONF" >/dev/null 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >/dev/null 2>&1 &
daemons+=($!)
state=
for _ in $(seq 150); do
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  for pid in "${daemons[@]}"; do
    kill -0 "$pid" 2>/dev/null || skip "a Slurm daemon exited on start-up (this machine cannot run it): $(tail -n 2 "$tmp"/slurm*.log 2>/dev/null | tr '\n' ' ')"
  done
  sleep 0.2
done
[ "$state" = idle ] || skip "the one-node cluster did not become idle in 30 s (node state '$state'): $(tail -n 2 "$tmp"/slurm*.log | tr '\n' ' ')"
say "cluster up in $(($(date +%s) - start_s)) s: node $node, $cpus CPUs, slurmctld port $ctld_port"

# --- The flight: 24 frames (fps 8, t = 0 .. 23/8 s exactly), 1280x720 (so that a task renders for
# about a second and the signals of part 2 land while it renders), thesis, climbing over a
# small fBm terrain (257 samples: the BVH is cheap, each task builds its own).
cat >"$tmp/flight.yaml" <<EOF
output: {width: 1280, height: 720, formats: [exr, png]}
camera: {vertical_fov_deg: 50}
flight:
  fps: 8
  keyframes:
    - {time_s: 0, position_m: [0, -30000, 3500], heading_deg: 20, pitch_deg: -6}
    - {time_s: 2.875, position_m: [2000, -26000, 6000], heading_deg: 30, pitch_deg: -8}
sun: {zenith_deg: 75, azimuth_deg: 100}
terrain: {type: fbm, fbm: {samples: 257}}
model: {name: thesis}
EOF
frames=24 shards=4

"$skyrender" render "$tmp/flight.yaml" --out "$tmp/one" --threads "$cpus" >/dev/null
n=$(find "$tmp/one" -name 'frame_*.exr' | wc -l)
[ "$n" -eq "$frames" ] || fail "the one run wrote $n frames, not $frames"

# The frame files of folder $1 (optionally only shard $2 of $shards) against the one run's:
# prints the number of frame files present; fails on a file with other bytes or a stray file.
frame_name() { printf 'frame_%05d' "$1"; }
check_frames() {
  local dir=$1 only=${2:-} count=0 f k
  for ((k = 0; k < frames; k++)); do
    if [ -n "$only" ] && [ $((k % shards)) -ne "$only" ]; then continue; fi
    for f in "$(frame_name "$k").exr" "$(frame_name "$k").png"; do
      [ -e "$dir/$f" ] || continue
      cmp -s "$tmp/one/$f" "$dir/$f" || fail "$dir/$f differs from the one run's $f"
      count=$((count + 1))
    done
  done
  local stray
  stray=$(find "$dir" -maxdepth 1 -type f ! -name 'frame_*.exr' ! -name 'frame_*.png' \
    ! -name 'fps.shard-*-of-4.csv' ! -name 'run.shard-*-of-4.json' -printf '%f ')
  [ -z "$stray" ] || fail "unexpected files in $dir (temporary or partial?): $stray"
  echo "$count"
}

submit() {  # submit OUT_DIR ARRAY -> job id
  SKYRENDER=$skyrender sbatch --parsable --array="$2" --cpus-per-task=1 --time=10 \
    --output="$tmp/logs/%A_%a.log" --chdir="$tmp" "$job_script" "$tmp/flight.yaml" "$1" "$shards" |
    cut -d';' -f1
}
wait_done() {  # wait_done JOB_ID: until no task of the job is pending or running (120 s at most)
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  fail "job $1 still queued or running after 120 s: $(squeue -h -j "$1" | tr '\n' ' ')"
}
task_state() { scontrol show job "$1_$2" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
task_exit() { scontrol show job "$1_$2" | sed -n 's/.*[^a-zA-Z]ExitCode=\([0-9:]*\).*/\1/p' | head -n 1; }

# --- 1. The whole flight as an array of 4 tasks.
t0=$(date +%s%N)
job=$(submit "$tmp/out/array" "0-$((shards - 1))")
wait_done "$job"
for ((i = 0; i < shards; i++)); do
  s=$(task_state "$job" "$i")
  [ "$s" = COMPLETED ] || fail "task ${job}_$i ended $s (exit $(task_exit "$job" "$i")); log: $(tail -n 3 "$tmp/logs/${job}_$i.log" 2>/dev/null | tr '\n' ' ')"
done
n=$(check_frames "$tmp/out/array")
[ "$n" -eq $((2 * frames)) ] || fail "the array wrote $n frame files, not $((2 * frames))"
say "1. array of $shards tasks: $frames frames, the bytes of the one run ($((($(date +%s%N) - t0) / 1000000)) ms)"

# --- 2. While the array renders: task 1 is cancelled (scancel) after its first frame and task 2
# gets the time limit's warning (USR1 to its batch script, as --signal=B:USR1@120 sends it) after
# its first frame. Task 1 must end CANCELLED with complete frames only, task 2 must requeue itself
# and resume; then task 1 is submitted alone again and renders only its missing frames.
victim=1 warned=2
per_task=$((frames / shards))
# until_frame JOB TASK: until the task's first frame is written or the task is no longer running.
until_frame() {
  local f
  f=$tmp/out/$out_name/$(frame_name "$2").png
  for _ in $(seq 6000); do
    [ -e "$f" ] && return 0
    [ -z "$(squeue -h -j "$1_$2" 2>/dev/null)" ] && return 0
    sleep 0.01
  done
}
json_count() { sed -n "s/.*\"$2\": *\\([0-9]*\\).*/\\1/p" "$1"; }
attempt=0
while :; do
  attempt=$((attempt + 1))
  out_name=cancel-$attempt
  out=$tmp/out/$out_name
  t0=$(date +%s%N)
  job=$(submit "$out" "0-$((shards - 1))")
  until_frame "$job" "$victim"
  scancel "${job}_$victim"
  until_frame "$job" "$warned"
  scancel --batch --signal=USR1 "${job}_$warned" 2>/dev/null || true
  wait_done "$job"
  s=$(task_state "$job" "$victim")
  kept=$(check_frames "$out" "$victim")
  restarts=$(scontrol show job "${job}_$warned" | sed -n 's/.*Restarts=\([0-9]*\).*/\1/p' | head -n 1)
  skipped_w=$(json_count "$out/run.shard-$warned-of-$shards.json" frames_skipped)
  # A signal that came after the task's last frame (or before its first) tests no resume: try
  # again, at most three times.
  if [ "$s" = CANCELLED ] && [ "$kept" -gt 0 ] && [ "$kept" -lt $((2 * per_task)) ] &&
    [ "${restarts:-0}" -eq 1 ] && [ "${skipped_w:-0}" -gt 0 ]; then
    break
  fi
  say "attempt $attempt: task $victim ended $s with $kept of its $((2 * per_task)) files, task $warned restarted ${restarts:-?} times and skipped ${skipped_w:-?} frames: again"
  [ "$attempt" -lt 3 ] || fail "three attempts did not land the signals while tasks $victim and $warned rendered"
done
for ((i = 0; i < shards; i++)); do
  [ "$i" -eq "$victim" ] && continue
  s=$(task_state "$job" "$i")
  [ "$s" = COMPLETED ] || fail "task ${job}_$i ended $s (exit $(task_exit "$job" "$i"))"
done
[ $((kept % 2)) -eq 0 ] || fail "the cancelled task left a frame with only one of its EXR and PNG"
rendered_w=$(json_count "$out/run.shard-$warned-of-$shards.json" frames_rendered)
[ "$rendered_w" -eq $((per_task - skipped_w)) ] ||
  fail "the requeued task $warned rendered $rendered_w frames after skipping $skipped_w (of $per_task)"
n=$(check_frames "$out" "$warned")
[ "$n" -eq $((2 * per_task)) ] || fail "the requeued task $warned left $n of its $((2 * per_task)) frame files"
say "2. task ${job}_$victim cancelled while rendering: $((kept / 2)) of its $per_task frames kept, complete, the one run's bytes"
say "   task ${job}_$warned warned of its time limit: requeued itself, resumed (skipped $skipped_w, rendered $rendered_w), the one run's bytes"

job2=$(submit "$out" "$victim")
wait_done "$job2"
s=$(task_state "$job2" "$victim")
[ "$s" = COMPLETED ] || fail "the resubmitted task ${job2}_$victim ended $s (exit $(task_exit "$job2" "$victim"))"
n=$(check_frames "$out")
[ "$n" -eq $((2 * frames)) ] || fail "after the resubmission $n frame files, not $((2 * frames))"
summary=$out/run.shard-$victim-of-$shards.json
skipped=$(json_count "$summary" frames_skipped)
rendered=$(json_count "$summary" frames_rendered)
[ "$skipped" = $((kept / 2)) ] && [ "$rendered" = $((per_task - kept / 2)) ] ||
  fail "the resubmitted task skipped ${skipped:-?} and rendered ${rendered:-?} frames; expected $((kept / 2)) and $((per_task - kept / 2))"
say "   task $victim resubmitted: skipped $skipped, rendered $rendered; all $frames frames the bytes of the one run ($((($(date +%s%N) - t0) / 1000000)) ms)"
say "PASS in $(($(date +%s) - start_s)) s"
