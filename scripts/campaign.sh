#!/usr/bin/env bash
# A Monte Carlo campaign (experiments/campaigns/README.md) as N shards
# (monte_carlo --shard K/N) merged by `monte_carlo merge`: on a Slurm cluster
# (a job array plus a merge job that depends on it) or on this machine with
# GNU parallel. Every shard runs with --resume into its own directory, so a
# requeued, preempted or rerun shard continues its journal (runs.csv) and no
# run is flown or counted twice. `scripts/campaign.sh --help` for usage.
#
# Under Slurm this file is also the batch script of both jobs (sbatch runs a
# copy of it with the arguments `shard ...` / `merge ...`), so every path it
# passes them is absolute.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

usage() {
  cat <<USAGE
usage: scripts/campaign.sh COMMAND [OPTIONS] [-- MONTE_CARLO_OPTIONS...]

Flies a Monte Carlo campaign as N shards (monte_carlo --shard K/N --resume,
shard K in OUT/shard_K/) and merges them (monte_carlo merge) into OUT/merged/:
the same files as one unsharded run (provenance.json aside).

Commands:
  slurm       submit an sbatch job array of N shard tasks (--array=0-(N-1), --requeue) and a
              merge job that runs once every task has succeeded (--dependency=afterok:ARRAY);
              prints array_job=ID and merge_job=ID on stdout; logs in OUT/logs/
  parallel    run the N shards on this machine with GNU parallel, J at a time, then merge;
              rerunning the same command resumes the shards that did not finish
  shard [K]   run shard K (default: \$SLURM_ARRAY_TASK_ID): what each array task and each
              parallel job runs
  merge       merge OUT/shard_0 .. OUT/shard_(N-1) into OUT/merged/

Options (--shards, --out and --bin for every command):
  --campaign FILE  campaign file (default: experiments/campaigns/standard.json of this checkout)
  --shards N       number of shards (default: 8)
  --out DIR        output directory (default: results/campaign)
  --bin PATH       the monte_carlo binary (default: \$QSDDRE_MONTE_CARLO, else
                   build/release/bin/monte_carlo of this checkout)
  --threads T      worker threads per shard (default: 1; slurm: also its --cpus-per-task)
  --jobs J         parallel: shards run at once (default: nproc = $(nproc 2>/dev/null || echo 1))
  --sbatch OPT     slurm: one more sbatch option for both jobs, repeatable
                   (e.g. --sbatch --partition=short --sbatch --time=02:00:00)
  --hold           slurm: submit the merge job held (scontrol release MERGE_ID starts it)
  --log FILE       shard, merge: append the output of monte_carlo to FILE
  --no-plots       slurm, parallel, merge: the merge draws no gnuplot figures
  -h, --help       this text

MONTE_CARLO_OPTIONS (after --) go to every shard, e.g. -- --runs 10000 --controller pd;
not --shard, --resume, --out, --campaign, --threads or --replay, which this script sets.

Requeue-safe: a task that is requeued or preempted runs the same command again;
--resume keeps the complete lines of its OUT/shard_K/runs.csv and flies only the
rest (a line cut short by the kill is dropped), and each shard writes only its
own directory, so merge sees every run exactly once. A lock (OUT/shard_K.lock)
keeps two copies of one shard from appending to one journal at once.

Exit codes: 0 done (slurm: submitted), 1 a shard, the merge or sbatch failed, 2 bad arguments.
USAGE
}

bad() {
  echo "campaign.sh: $*" >&2
  echo "campaign.sh: see scripts/campaign.sh --help" >&2
  exit 2
}
fail() { echo "campaign.sh: $*" >&2; exit 1; }

positive_integer() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || bad "$1 needs a positive integer, got '$2'"; }

[ $# -ge 1 ] || { usage >&2; exit 2; }
command="$1"
shift
case "$command" in
  -h|--help|help) usage; exit 0 ;;
  slurm|parallel|shard|merge) ;;
  *) bad "unknown command '$command'; valid commands: slurm, parallel, shard, merge" ;;
esac

campaign="$ROOT/experiments/campaigns/standard.json"
shards=8
out="results/campaign"
bin="${QSDDRE_MONTE_CARLO:-$ROOT/build/release/bin/monte_carlo}"
threads=1
jobs="$(nproc 2>/dev/null || echo 1)"
sbatch_options=()
hold=0
log=""
no_plots=0
shard_index=""
passthrough=()

# needs_value OPTION ARGC: the option takes one value.
needs_value() { [ "$2" -ge 2 ] || bad "$1 needs a value"; }
only_for() {  # only_for OPTION COMMAND...: the option belongs to these commands
  local option="$1" c
  shift
  for c in "$@"; do [ "$command" = "$c" ] && return 0; done
  bad "$option is an option of '$*', not of '$command'"
}

while [ $# -gt 0 ]; do
  case "$1" in
    --campaign) needs_value "$1" $#; only_for "$1" slurm parallel shard; campaign="$2"; shift 2 ;;
    --shards) needs_value "$1" $#; positive_integer "$1" "$2"; shards="$2"; shift 2 ;;
    --out) needs_value "$1" $#; out="$2"; shift 2 ;;
    --bin) needs_value "$1" $#; bin="$2"; shift 2 ;;
    --threads) needs_value "$1" $#; only_for "$1" slurm parallel shard; positive_integer "$1" "$2"; threads="$2"; shift 2 ;;
    --jobs) needs_value "$1" $#; only_for "$1" parallel; positive_integer "$1" "$2"; jobs="$2"; shift 2 ;;
    --sbatch) needs_value "$1" $#; only_for "$1" slurm; sbatch_options+=("$2"); shift 2 ;;
    --hold) only_for "$1" slurm; hold=1; shift ;;
    --log) needs_value "$1" $#; only_for "$1" shard merge; log="$2"; shift 2 ;;
    --no-plots) only_for "$1" slurm parallel merge; no_plots=1; shift ;;
    -h|--help) usage; exit 0 ;;
    --) only_for "MONTE_CARLO_OPTIONS (after --)" slurm parallel shard; shift; passthrough=("$@"); break ;;
    -*) bad "unknown option '$1'" ;;
    *)
      { [ "$command" = shard ] && [ -z "$shard_index" ]; } || bad "unexpected argument '$1'"
      [[ "$1" =~ ^(0|[1-9][0-9]*)$ ]] || bad "shard K must be an integer >= 0, got '$1'"
      shard_index="$1"; shift ;;
  esac
done

for a in "${passthrough[@]}"; do
  case "$a" in
    --shard|--shard=*|--resume|--out|--out=*|--campaign|--campaign=*|--threads|--threads=*|--replay|--replay=*)
      bad "'$a' after -- is set by this script (use its own --out, --campaign, --threads, --shards)" ;;
    merge) bad "'merge' after --: the merge is this script's 'merge' command" ;;
  esac
done

if [ "$command" != merge ]; then  # merge reads the campaign from the shards' campaign.json
  [ -f "$campaign" ] || bad "--campaign: no such file '$campaign'"
  campaign="$(realpath "$campaign")"
fi
{ [ -x "$bin" ] && [ -f "$bin" ]; } ||
  bad "monte_carlo not found at '$bin' (./qsddre build release, or pass --bin PATH)"
bin="$(realpath "$bin")"
out="$(realpath -m "$out")"

# shard_args: the arguments of this script's `shard` command, for the array task and parallel.
shard_args() {
  printf '%s\0' --shards "$shards" --out "$out" --bin "$bin" --campaign "$campaign" --threads "$threads"
  [ ${#passthrough[@]} -gt 0 ] && printf '%s\0' -- "${passthrough[@]}"
  return 0
}

merge_args() {
  printf '%s\0' --shards "$shards" --out "$out" --bin "$bin"
  [ "$no_plots" = 1 ] && printf '%s\0' --no-plots
  return 0
}

run_shard() {
  if [ -z "$shard_index" ]; then
    [ -n "${SLURM_ARRAY_TASK_ID:-}" ] || bad "shard needs K (or \$SLURM_ARRAY_TASK_ID, set in a Slurm array task)"
    shard_index="$SLURM_ARRAY_TASK_ID"
  fi
  [ "$shard_index" -lt "$shards" ] || bad "shard $shard_index is outside 0..$((shards - 1)) of --shards $shards"
  mkdir -p "$out"
  if [ -n "$log" ]; then mkdir -p "$(dirname "$log")"; exec >>"$log" 2>&1; fi
  echo "campaign.sh: shard $shard_index/$shards on $(hostname -s)${SLURM_ARRAY_JOB_ID:+, Slurm job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID:-}}${SLURM_RESTART_COUNT:+ (restart $SLURM_RESTART_COUNT)}, $(date -u +%FT%TZ)" >&2
  # flock: a second copy of this shard (a requeue racing a task still running) waits, then resumes.
  exec flock "$out/shard_$shard_index.lock" "$bin" --campaign "$campaign" --shard "$shard_index/$shards" --resume \
    --threads "$threads" --no-plots --out "$out/shard_$shard_index" "${passthrough[@]}"
}

run_merge() {
  local parts=() k
  for ((k = 0; k < shards; k++)); do
    [ -f "$out/shard_$k/campaign.json" ] || fail "merge: shard $k has not run: no $out/shard_$k/campaign.json"
    parts+=("$out/shard_$k")
  done
  if [ -n "$log" ]; then mkdir -p "$(dirname "$log")"; exec >>"$log" 2>&1; fi
  local plots=()
  [ "$no_plots" = 1 ] && plots=(--no-plots)
  "$bin" merge "${plots[@]}" --out "$out/merged" "${parts[@]}" ||
    fail "merge: monte_carlo merge failed (exit $?)"
  echo "campaign.sh: merged $shards shards into $out/merged/" >&2
}

run_parallel() {
  command -v parallel >/dev/null 2>&1 || fail "GNU parallel not found (Debian package parallel)"
  mkdir -p "$out/logs"
  local args=()
  mapfile -d '' args < <(shard_args)
  echo "campaign.sh: $shards shards, $jobs at a time; logs in $out/logs/" >&2
  # -q: the command's words are passed as they are (paths with spaces); {} is the shard index.
  if ! seq 0 $((shards - 1)) | parallel -q --jobs "$jobs" --halt soon,fail=1 --joblog "$out/logs/parallel.joblog" \
      "$ROOT/scripts/campaign.sh" shard {} --log "$out/logs/shard_{}.log" "${args[@]}"; then
    fail "a shard failed (exit codes in $out/logs/parallel.joblog, output in $out/logs/shard_K.log); the same command resumes them"
  fi
  local merge=()
  mapfile -d '' merge < <(merge_args)
  "$ROOT/scripts/campaign.sh" merge --log "$out/logs/merge.log" "${merge[@]}" ||
    fail "the merge failed (see $out/logs/merge.log)"
  cat "$out/merged/table.md"
  echo "campaign.sh: results in $out/merged/" >&2
}

run_slurm() {
  command -v sbatch >/dev/null 2>&1 || fail "sbatch not found (a Slurm client: Debian package slurm-client)"
  mkdir -p "$out/logs"
  local self args=() merge=() held=() array_job merge_job
  self="$(realpath "${BASH_SOURCE[0]}")"
  mapfile -d '' args < <(shard_args)
  mapfile -d '' merge < <(merge_args)
  [ "$hold" = 1 ] && held=(--hold)
  # --open-mode=append: a requeued task adds to its log instead of truncating it.
  array_job="$(sbatch --parsable --job-name=qsddre-campaign --array="0-$((shards - 1))" --requeue \
    --open-mode=append --cpus-per-task="$threads" --output="$out/logs/shard_%a.log" "${sbatch_options[@]}" \
    "$self" shard "${args[@]}")" || fail "sbatch of the shard array failed"
  array_job="${array_job%%;*}"  # --parsable: ID[;CLUSTER]
  merge_job="$(sbatch --parsable --job-name=qsddre-campaign-merge --dependency="afterok:$array_job" \
    --kill-on-invalid-dep=yes --requeue --open-mode=append --output="$out/logs/merge.log" "${held[@]}" \
    "${sbatch_options[@]}" "$self" merge "${merge[@]}")" ||
    { scancel "$array_job" || true; fail "sbatch of the merge job failed (array job $array_job cancelled)"; }
  merge_job="${merge_job%%;*}"
  echo "array_job=$array_job"
  echo "merge_job=$merge_job"
  echo "campaign.sh: submitted $shards shard tasks (job $array_job) and the merge (job $merge_job$([ "$hold" = 1 ] && echo ", held")); results in $out/merged/, logs in $out/logs/; squeue -j $array_job,$merge_job" >&2
}

case "$command" in
  slurm) run_slurm ;;
  parallel) run_parallel ;;
  shard) run_shard ;;
  merge) run_merge ;;
esac
