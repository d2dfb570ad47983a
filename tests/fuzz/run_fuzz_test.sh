#!/usr/bin/env bash
# One fuzz target's CTest run (tests/fuzz/CMakeLists.txt):
#   run_fuzz_test.sh TARGET_BINARY SCRATCH_CORPUS SEED_CORPUS SECONDS CRASH_DIR [LIBFUZZER_FLAGS...]
# Copies nothing into the seed corpus (tests/fuzz/corpus/NAME, in git): new
# inputs go to SCRATCH_CORPUS (emptied first); a crash is written to CRASH_DIR
# and fails the test, with how to reproduce it and keep it as a regression input.
set -uo pipefail
bin=$1 scratch=$2 seeds=$3 seconds=$4 crashes=$5
shift 5
rm -rf "$scratch"
mkdir -p "$scratch" "$crashes"
# -fork would use more cores than CI has; one process, one job.
"$bin" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$crashes/" "$@" "$scratch" "$seeds"
rc=$?
if [[ $rc -ne 0 ]]; then
  name=$(basename "$bin")
  echo "$name: FAILED (exit $rc); the input is in $crashes/" >&2
  echo "reproduce: $bin $crashes/<crash-file>" >&2
  echo "after the fix keep it: cp $crashes/<crash-file> tests/fuzz/corpus/${name#fuzz_}/regress-<what>" >&2
fi
exit $rc
