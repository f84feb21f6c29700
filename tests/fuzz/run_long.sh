#!/usr/bin/env bash
# Runs every libFuzzer target for longer than CTest does (default 600 s each), one after another,
# and prints one line per target: executions, coverage (edges, features), corpus size, findings.
#   bash tests/fuzz/run_long.sh <build dir> [seconds per target] [target ...]
# Builds the targets first. A finding leaves its input in <build>/tests/fuzz/artifacts/ and makes
# the script exit 1 after the other targets have run. docs/faults.md records the last run.
set -euo pipefail

build=${1:?usage: run_long.sh <build dir> [seconds] [target ...]}
seconds=${2:-600}
shift $(( $# >= 2 ? 2 : 1 ))
targets_file="$build/tests/fuzz/targets.txt"
[ -f "$targets_file" ] || { echo "run_long.sh: $targets_file missing (configure with clang++ installed)" >&2; exit 2; }

status=0
while read -r name binary work_corpus seed_corpus options; do
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  cmake --build "$build" --target "$name" > /dev/null
  log="$build/tests/fuzz/$name.long.log"
  # shellcheck disable=SC2086  # options is a list of flags
  if "$binary" -max_total_time="$seconds" $options "$work_corpus" "$seed_corpus" > "$log" 2>&1; then
    finding=none
  else
    finding="see $log"
    status=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  done_line=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$done_line")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$done_line")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<< "$done_line")
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  printf '%-18s %6ss  executions %-10s cov %-6s ft %-6s corpus %-12s peak_rss %s MB  findings %s\n' \
         "$name" "$seconds" "${runs:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "${rss:-?}" "$finding"
done < "$targets_file"
exit $status
