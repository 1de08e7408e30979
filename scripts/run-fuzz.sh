#!/usr/bin/env bash
# Runs every libFuzzer target of a TAUT_FUZZ build for a set number of executions, from a copy of
# its corpus in tests/fuzz/corpus (the repository's corpus is never written to). Prints one line
# per target (executions, seconds, findings) and writes them to BUILD/fuzz-report.tsv; inputs that
# crash, hang (over 20 s), run out of memory or trip a sanitizer go to BUILD/findings/TARGET/.
# Exit code 1 when anything was found. (Inputs slower than 10 s but under the timeout are listed
# as slow-unit-* without counting: on a shared 2-core machine they are the machine's pauses.)
#   scripts/run-fuzz.sh BUILD RUNS [TARGET...]
set -uo pipefail
build=$1
runs=$2
shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(vect tsv json pd dt surface struts checkpoint); fi
root=$(cd "$(dirname "$0")/.." && pwd)
report="$build/fuzz-report.tsv"
printf 'target\texecutions\tseconds\tfindings\tdate\n' > "$report"
rm -rf "$build/findings"
status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  cp -n "$root/tests/fuzz/corpus/$t"/* "$work"/ 2>/dev/null || true
  log="$build/fuzz-$t.log"
  start=$(date +%s)
  "$build/bin/fuzz_$t" -runs="$runs" -timeout=20 -rss_limit_mb=4096 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work" > "$log" 2>&1
  rc=$?
  seconds=$(( $(date +%s) - start ))
  executed=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  found=$(find "$findings" -type f ! -name 'slow-unit-*' | wc -l)
  printf '%s\t%s\t%s\t%s\t%s\n' "$t" "${executed:-0}" "$seconds" "$found" "$(date -u +%F)" >> "$report"
  printf 'fuzz %-10s %10s executions %5s s  findings %s\n' "$t" "${executed:-0}" "$seconds" "$found"
  if [ $rc -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    echo "fuzz $t: exit $rc; see $log and $findings/" >&2
    grep -m5 -E 'ERROR|SUMMARY|runtime error' "$log" >&2
  fi
done
exit $status
