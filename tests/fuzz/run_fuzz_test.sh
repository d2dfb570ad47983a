#!/usr/bin/env bash
# One fuzz target's CTest run (tests/fuzz/CMakeLists.txt):
#   run_fuzz_test.sh TARGET_BINARY SCRATCH_CORPUS SEED_CORPUS SECONDS CRASH_DIR [LIBFUZZER_FLAGS...]
# Writes nothing into the seed corpus (tests/fuzz/corpus/NAME, in git): new
# inputs go to SCRATCH_CORPUS (emptied first). libFuzzer's log goes to
# SCRATCH_CORPUS.log; the test prints its last status line and final
# statistics (executions, cov, ft), or on a failure the end of the log, the
# input written to CRASH_DIR, how to reproduce it and keep it as a regression input.
set -uo pipefail
bin=$1 scratch=$2 seeds=$3 seconds=$4 crashes=$5
shift 5
name=$(basename "$bin")
log=$scratch.log
rm -rf "$scratch"
mkdir -p "$scratch" "$crashes"
# One process, one job: -fork / -jobs would take cores the rest of the run needs.
"$bin" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$crashes/" "$@" "$scratch" "$seeds" \
  >"$log" 2>&1
rc=$?
if [[ $rc -ne 0 ]]; then
  tail -n 60 "$log"
  echo "$name: FAILED (exit $rc); the input is in $crashes/ (full log: $log)"
  echo "reproduce: $bin $crashes/<crash-file>"
  echo "after the fix keep it: cp $crashes/<crash-file> tests/fuzz/corpus/${name#fuzz_}/regress-<what-it-found>"
  exit $rc
fi
last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
echo "$name: $runs runs in $seconds s; last: $last"
grep -E '^(Done|stat::)' "$log"
