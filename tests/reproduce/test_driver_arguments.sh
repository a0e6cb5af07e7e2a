#!/usr/bin/env bash
# The ./qsddre driver rejects arguments a subcommand does not take (exit 2,
# a message naming the argument) before it builds or runs anything, and
# `--help` of a subcommand prints usage without running it.
set -uo pipefail
DRIVER="$1"
failures=0

expect() {  # expect CODE PATTERN ARGS...: exit code CODE and PATTERN in the output
  local code="$1" pattern="$2"; shift 2
  local output rc
  output="$(timeout 20 "$DRIVER" "$@" 2>&1)"; rc=$?
  if [ "$rc" != "$code" ] || ! grep -q -- "$pattern" <<<"$output"; then
    echo "FAIL: ./qsddre $* -> exit $rc (want $code), output: $output" >&2
    failures=$((failures + 1))
  fi
}

expect 2 "setup takes no arguments" setup extra
expect 2 "help takes no arguments" help extra
expect 2 "at most one PRESET" build release debug
expect 2 "at most one PRESET" test release debug
expect 2 "unknown preset 'nope'" build nope
expect 2 "reproduce takes only --quick and --update-papers, got '--bogus'" reproduce --bogus
expect 2 "needs the full run" reproduce --quick --update-papers
expect 2 "bench --repetitions needs a positive integer" bench --repetitions 0
expect 2 "bench --repetitions needs a positive integer" bench --repetitions
expect 2 "bench takes one FILTER" bench a b
expect 2 "bench takes \[FILTER\] \[--repetitions N\], got '--bogus'" bench --bogus
expect 0 "usage: ./qsddre bench \[FILTER\] \[--repetitions N\]" bench --help
expect 2 "fuzz takes" fuzz 10 20
expect 2 "fuzz takes SECONDS" fuzz -5
expect 2 "unknown command 'nope'" nope
expect 0 "reproduce \[--quick\] \[--update-papers\]" help
expect 0 "usage: ./qsddre" reproduce --help

if [ "$failures" -gt 0 ]; then echo "$failures driver argument check(s) failed" >&2; exit 1; fi
echo "driver argument handling: every check passed"
