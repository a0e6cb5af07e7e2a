#!/usr/bin/env bash
# scripts/campaign.sh on a real single-node Slurm and on GNU parallel: a small
# campaign flown as 3 shards and merged must give the same files, byte for
# byte, as one unsharded run of monte_carlo (provenance.json, which records
# the command line, aside). Requeue is exercised: after the array has run,
# shard 1's journal is cut back to what a task killed mid-run leaves (two
# runs and half a line), shards 1 and 2 are requeued with `scontrol requeue`,
# and the merge, released only then, must still equal the unsharded run, with
# shard 1 resuming its two runs and shard 2 flying nothing again. Then a
# task is requeued while it runs (one shard of 600 short runs, requeued once
# 5 are in its journal): Slurm kills it, and its rerun must resume what the
# killed run had journalled and merge to the unsharded run's files. The
# parallel script is rerun the same way after cutting one journal.
#
# The test starts munged, slurmctld and slurmd itself (a generated slurm.conf
# for this host, state and spool in a temporary directory, no cgroups) and
# stops them on exit. It needs root and the Debian packages slurm-wlm, munge
# and parallel: without them it fails under CI (CI runs as root and installs
# them) and is skipped (exit 77) elsewhere.
#
#   test_campaign_engines.sh MONTE_CARLO CAMPAIGN_SH
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 MONTE_CARLO CAMPAIGN_SH" >&2; exit 2; }
monte_carlo="$1"
campaign_sh="$2"
readonly kSkip=77
readonly kTimeoutS=120  # one wait (daemon start, a job array, a merge); each takes seconds
readonly kShards=3
campaign_args=(--runs 12 --quick --tf 0.5)  # 60 runs, ~0.3 s of CPU in all
readonly kRunsPerShard=20                   # 12 cases / 3 shards x 5 controllers

unavailable() {
  if [ -n "${CI:-}" ]; then
    echo "FAIL: $* (CI runs as root and ./qsddre setup installs slurm-wlm, munge and parallel)" >&2
    exit 1
  fi
  echo "SKIP: $*" >&2
  exit "$kSkip"
}
[ "$(id -u)" -eq 0 ] || unavailable "needs root (it starts slurmctld, slurmd and munged with SlurmUser=root)"
for tool in mungekey munged slurmctld slurmd sbatch squeue scontrol sinfo scancel parallel python3; do
  command -v "$tool" >/dev/null 2>&1 || unavailable "$tool not found (Debian packages slurm-wlm, munge, parallel)"
done

start_s="$(date +%s.%N)"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/qsddre_campaign_engines.XXXXXX")"
chmod 711 "$tmp"  # munged: every directory above its socket must be searchable by all
cd "$tmp"
daemon_pids=()
slurm_jobs=()

show_logs() {
  local f
  for f in "$tmp"/*.log "$tmp"/slurm/logs/*.log "$tmp"/parallel/logs/*; do
    [ -f "$f" ] || continue
    echo "----- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
  if [ -n "${SLURM_CONF:-}" ]; then squeue -t all -r -o "%i %T %r" >&2 2>/dev/null || true; fi
}

cleanup() {
  local status=$? pid i
  trap - EXIT
  if [ "$status" -ne 0 ]; then
    echo "FAIL (exit $status); logs:" >&2
    show_logs
  fi
  if [ ${#slurm_jobs[@]} -gt 0 ]; then  # no job step may outlive slurmd
    scancel "${slurm_jobs[@]}" 2>/dev/null || true
    for ((i = 0; i < 20; i++)); do
      [ -z "$(squeue -h -t running,completing -j "$(IFS=,; echo "${slurm_jobs[*]}")" 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; i--)); do kill "${daemon_pids[i]}" 2>/dev/null || true; done  # slurmd first
  for pid in "${daemon_pids[@]}"; do
    for ((i = 0; i < 20; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# wait_until WHAT COMMAND...: poll COMMAND every poll_s seconds until it succeeds, at most kTimeoutS.
poll_s=0.5
wait_until() {
  local what="$1" deadline
  shift
  deadline=$(($(date +%s) + kTimeoutS))
  until "$@"; do
    [ "$(date +%s)" -lt "$deadline" ] || fail "timed out after $kTimeoutS s waiting for $what"
    sleep "$poll_s"
  done
}

# jobs_completed ID: every job (array task) of ID has completed; a failed one fails the test.
jobs_completed() {
  local states
  states="$(squeue -h -r -t all -j "$1" -o %T | sort -u | tr '\n' ' ')"
  case "$states" in
    *FAIL*|*CANCEL*|*TIMEOUT*|*OUT_OF_MEMORY*|*DEADLINE*|*PREEMPT*) fail "job $1 ended as: $states" ;;
  esac
  [ "$states" = "COMPLETED " ]
}

# completed_after_restart TASK: the task ran again after a requeue and completed.
completed_after_restart() {
  local line
  line="$(scontrol -o show job "$1")"
  [[ "$line" == *"JobState=COMPLETED"* && "$line" == *"Restarts=1"* ]]
}

# same_as_unsharded DIR [REFERENCE]: every file of the unsharded run REFERENCE (default $tmp/unsharded)
# but provenance.json is in DIR, byte for byte.
same_as_unsharded() {
  local f name compared=0
  for f in "${2:-$tmp/unsharded}"/*; do
    name="$(basename "$f")"
    [ "$name" = provenance.json ] && continue
    cmp "$f" "$1/$name" || fail "$1/$name differs from the unsharded run's"
    compared=$((compared + 1))
  done
  [ "$compared" -ge 7 ] || fail "only $compared files compared"  # runs.csv, table.{md,csv}, campaign.json, 3 histograms
  echo "  $1: $compared files equal the unsharded run's"
}

# cut_journal SHARD_DIR: what a kill in the middle of the third run's line leaves.
cut_journal() {
  local runs="$1/runs.csv" keep
  keep=$(($(head -n 3 "$runs" | wc -c) + 9))  # header + 2 runs + 9 characters
  head -c "$keep" "$runs" >"$runs.cut"
  mv "$runs.cut" "$runs"
}

journal_runs() {  # journal_runs SHARD_DIR: the complete runs in its journal
  local lines
  [ -f "$1/runs.csv" ] || { echo 0; return; }
  lines="$(wc -l <"$1/runs.csv")"
  echo $((lines > 0 ? lines - 1 : 0))
}

expect_in_log() {  # expect_in_log FILE TEXT
  grep -qF -- "$2" "$1" || fail "$1 does not say \"$2\""
}

# The references: the same campaigns, one unsharded run each. The live campaign: one shard of 600
# cheap runs (~2 s), requeued while it runs as soon as 5 runs are in its journal.
live_args=(--runs 600 --quick --tf 5 --controller pd)
readonly kLiveRuns=600
"$monte_carlo" "${campaign_args[@]}" --threads 1 --no-plots --out "$tmp/unsharded" >/dev/null 2>"$tmp/unsharded.log" ||
  fail "the unsharded run failed"
"$monte_carlo" "${live_args[@]}" --threads 1 --no-plots --out "$tmp/live_unsharded" >/dev/null \
  2>"$tmp/live_unsharded.log" || fail "the unsharded run of the live campaign failed"

# ---- A single-node Slurm cluster of this host.
host="$(hostname -s)"
read -r controller_port node_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
mkdir -m 755 "$tmp/munge"
mkdir "$tmp/state" "$tmp/spool"
mungekey --create --keyfile="$tmp/munge.key"
munged --foreground --key-file="$tmp/munge.key" --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munged.pid" \
  --seed-file="$tmp/munged.seed" --log-file="$tmp/munged.log" >"$tmp/munged.out.log" 2>&1 &
daemon_pids+=($!)
wait_until "munged's socket" test -S "$tmp/munge/munge.socket"

# cred_expire=5: a requeued job is eligible again after cred_expire + 1 s (default 120 s; 5 is the
# least Slurm takes: cred_expire=1 gave the default).
# sched_interval=1: the main scheduler looks at pending jobs every second (default 60 s).
cat >"$tmp/slurm.conf" <<CONF
ClusterName=qsddretest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$controller_port
SlurmdPort=$node_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket,cred_expire=5
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
MpiDefault=none
SwitchType=switch/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MailProg=/bin/true
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -c -f "$SLURM_CONF" >"$tmp/slurmctld.out.log" 2>&1 &
daemon_pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$tmp/slurmd.out.log" 2>&1 &
daemon_pids+=($!)
node_idle() { [ "$(sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ]; }
wait_until "node $host idle in sinfo" node_idle
echo "slurm: cluster up after $(awk -v a="$start_s" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"

# ---- The Slurm array + merge, the merge held until the requeued tasks are done.
# submit OUT SHARDS MONTE_CARLO_OPTIONS...: campaign.sh slurm, the merge held; sets array_job, merge_job.
submit() {
  local out="$1" shards="$2" submitted
  shift 2
  submitted="$("$campaign_sh" slurm --hold --shards "$shards" --out "$out" --bin "$monte_carlo" --no-plots -- "$@")"
  array_job="$(sed -n 's/^array_job=//p' <<<"$submitted")"
  merge_job="$(sed -n 's/^merge_job=//p' <<<"$submitted")"
  { [ -n "$array_job" ] && [ -n "$merge_job" ]; } || fail "campaign.sh slurm printed no job ids: $submitted"
  slurm_jobs+=("$array_job" "$merge_job")
}
submit "$tmp/slurm" "$kShards" "${campaign_args[@]}"
main_array="$array_job" main_merge="$merge_job"
wait_until "array job $main_array" jobs_completed "$main_array"
[ "$(squeue -h -j "$main_merge" -o %T)" = PENDING ] || fail "the held merge job $main_merge is not pending"

cut_journal "$tmp/slurm/shard_1"
scontrol requeue "${main_array}_1,${main_array}_2"

# ---- While those wait out the requeue delay: a task requeued while it runs. Slurm kills it
# mid-campaign, and its rerun resumes the journal the killed run left.
submit "$tmp/live" 1 "${live_args[@]}"
live_array="$array_job" live_merge="$merge_job"
live_task_running() {
  [ "$(squeue -h -j "${live_array}_0" -o %T)" = RUNNING ] && [ "$(journal_runs "$tmp/live/shard_0")" -ge 5 ]
}
poll_s=0.1 wait_until "task ${live_array}_0 running with 5 runs done" live_task_running
scontrol requeue "${live_array}_0"

wait_until "requeued task ${main_array}_1" completed_after_restart "${main_array}_1"
wait_until "requeued task ${main_array}_2" completed_after_restart "${main_array}_2"
expect_in_log "$tmp/slurm/logs/shard_1.log" "dropped a truncated last line"
expect_in_log "$tmp/slurm/logs/shard_1.log" "$((kRunsPerShard - 2)) runs to fly (2 resumed)"
expect_in_log "$tmp/slurm/logs/shard_2.log" "0 runs to fly ($kRunsPerShard resumed)"
scontrol release "$main_merge"
wait_until "merge job $main_merge" jobs_completed "$main_merge"
same_as_unsharded "$tmp/slurm/merged"

wait_until "requeued running task ${live_array}_0" completed_after_restart "${live_array}_0"
resumed="$(sed -n 's/.*runs to fly (\([0-9]*\) resumed).*/\1/p' "$tmp/live/logs/shard_0.log" | tail -n 1)"
{ [ -n "$resumed" ] && [ "$resumed" -ge 5 ] && [ "$resumed" -lt "$kLiveRuns" ]; } ||
  fail "the requeued running task resumed '${resumed}' runs, not 5 .. $((kLiveRuns - 1)): was it killed mid-campaign?"
expect_in_log "$tmp/live/logs/shard_0.log" "(restart 1)"
scontrol release "$live_merge"
wait_until "merge job $live_merge" jobs_completed "$live_merge"
same_as_unsharded "$tmp/live/merged" "$tmp/live_unsharded"
echo "slurm: a running task requeued after its journal had 5 runs resumed $resumed of $kLiveRuns"
echo "slurm: array, requeue and merge done after $(awk -v a="$start_s" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"

# ---- GNU parallel, then a rerun after cutting a journal.
export PARALLEL_HOME="$tmp/parallel_home"  # parallel's own files stay in the temporary directory
parallel_run() {
  "$campaign_sh" parallel --shards "$kShards" --jobs 2 --out "$tmp/parallel" --bin "$monte_carlo" --no-plots \
    -- "${campaign_args[@]}" >/dev/null
}
parallel_run || fail "campaign.sh parallel failed"
same_as_unsharded "$tmp/parallel/merged"
cut_journal "$tmp/parallel/shard_0"
rm -r "$tmp/parallel/merged"
parallel_run || fail "campaign.sh parallel (rerun) failed"
expect_in_log "$tmp/parallel/logs/shard_0.log" "$((kRunsPerShard - 2)) runs to fly (2 resumed)"
expect_in_log "$tmp/parallel/logs/shard_2.log" "0 runs to fly ($kRunsPerShard resumed)"
same_as_unsharded "$tmp/parallel/merged"

echo "campaign engines: Slurm (requeue of a finished and of a running task) and GNU parallel (a rerun) merge to the unsharded run's files;" \
  "$(awk -v a="$start_s" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"
