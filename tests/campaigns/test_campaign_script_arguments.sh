#!/usr/bin/env bash
# scripts/campaign.sh rejects bad arguments before it runs or submits anything:
# exit 2, a message naming the problem, no output directory created; --help
# prints the usage; `merge` of a shard that has not run exits 1 naming it.
#
#   test_campaign_script_arguments.sh MONTE_CARLO CAMPAIGN_SH
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 MONTE_CARLO CAMPAIGN_SH" >&2; exit 2; }
monte_carlo="$1"
campaign_sh="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/qsddre_campaign_arguments.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
out="$tmp/out"
failures=0
unset SLURM_ARRAY_TASK_ID

expect() {  # expect CODE PATTERN ARGS...: exit code CODE, PATTERN in the output, $out not created
  local code="$1" pattern="$2"
  shift 2
  local output rc
  output="$(timeout 20 "$campaign_sh" "$@" 2>&1)"
  rc=$?
  if [ "$rc" != "$code" ] || ! grep -qF -- "$pattern" <<<"$output"; then
    echo "FAIL: campaign.sh $* -> exit $rc (want $code), output: $output" >&2
    failures=$((failures + 1))
  fi
  if [ "$code" != 0 ] && [ -e "$out" ]; then
    echo "FAIL: campaign.sh $* created $out" >&2
    failures=$((failures + 1))
    rm -rf "$out"
  fi
}

bin=(--bin "$monte_carlo" --out "$out")
expect 0 "usage: scripts/campaign.sh COMMAND" --help
expect 0 "usage: scripts/campaign.sh COMMAND" parallel --help
expect 2 "usage: scripts/campaign.sh COMMAND"
expect 2 "unknown command 'run'; valid commands: slurm, parallel, shard, merge" run
expect 2 "--shards needs a positive integer, got '0'" parallel --shards 0 "${bin[@]}"
expect 2 "--shards needs a positive integer, got 'x'" slurm --shards x "${bin[@]}"
expect 2 "--shards needs a value" parallel --shards
expect 2 "--threads needs a positive integer, got '-1'" shard 0 --threads -1 "${bin[@]}"
expect 2 "--jobs is an option of 'parallel', not of 'slurm'" slurm --jobs 2 "${bin[@]}"
expect 2 "--hold is an option of 'slurm', not of 'parallel'" parallel --hold "${bin[@]}"
expect 2 "--campaign is an option of 'slurm parallel shard', not of 'merge'" merge --campaign x "${bin[@]}"
expect 2 "unknown option '--bogus'" parallel --bogus "${bin[@]}"
expect 2 "unexpected argument 'extra'" parallel extra "${bin[@]}"
expect 2 "--campaign: no such file '$tmp/none.json'" parallel --campaign "$tmp/none.json" "${bin[@]}"
expect 2 "monte_carlo not found at '$tmp/no_binary'" parallel --bin "$tmp/no_binary" --out "$out"
expect 2 "'--shard' after -- is set by this script" parallel "${bin[@]}" -- --runs 10 --shard 0/2
expect 2 "'--out=x' after -- is set by this script" slurm "${bin[@]}" -- --out=x
expect 2 "'--resume' after -- is set by this script" shard 0 "${bin[@]}" -- --resume
expect 2 "'merge' after --" parallel "${bin[@]}" -- merge
expect 2 "MONTE_CARLO_OPTIONS (after --) is an option of 'slurm parallel shard', not of 'merge'" merge "${bin[@]}" -- --runs 3
expect 2 "shard K must be an integer >= 0, got 'one'" shard one "${bin[@]}"
expect 2 "shard 3 is outside 0..2 of --shards 3" shard 3 --shards 3 "${bin[@]}"
expect 2 "shard needs K (or \$SLURM_ARRAY_TASK_ID" shard --shards 3 "${bin[@]}"
mkdir -p "$tmp/ran/shard_0"
cp "$(dirname "$campaign_sh")/../experiments/campaigns/standard.json" "$tmp/ran/shard_0/campaign.json"
expect 1 "merge: shard 1 has not run: no $tmp/ran/shard_1/campaign.json" merge --shards 2 --bin "$monte_carlo" --out "$tmp/ran"
[ -e "$tmp/ran/merged" ] && { echo "FAIL: merge of a missing shard created $tmp/ran/merged" >&2; failures=$((failures + 1)); }

if [ "$failures" -gt 0 ]; then echo "$failures campaign.sh argument check(s) failed" >&2; exit 1; fi
echo "campaign.sh argument handling: every check passed"
