#!/usr/bin/env bash
# Runs each libFuzzer target for a set time on its corpus and prints what it did: executions,
# coverage (libFuzzer's cov: edges and ft: features), corpus size, wall time. Each fuzzer is one
# process on one core, so as many run at once as there are cores (FUZZ_JOBS overrides); each
# still gets its full time. Exits 1 if any found a crash.
set -uo pipefail
build=$1
seconds=$2
shift 2
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs=${FUZZ_JOBS:-$(nproc)}
mkdir -p "$build/crashes"

# run_one NAME: the fuzzer's run, its summary line in $build/NAME.summary, exit 1 on a finding.
run_one() {
  local name=$1 work="$build/corpus/$1" log="$build/$1.log" t0 rc
  mkdir -p "$work"
  t0=$(date +%s)
  # The seeds stay as committed; what the fuzzer adds goes to the working corpus.
  "$build/fuzz/${name}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/crashes/$name-" "$work" "$root/fuzz/corpus/$name" \
    >"$log" 2>&1
  rc=$?
  local wall=$(($(date +%s) - t0))
  local runs last cov ft corp
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*')
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*')
  corp=$(echo "$last" | grep -o 'corp: [0-9]*' | grep -o '[0-9]*')
  if [ $rc -eq 0 ]; then
    echo "fuzz $name: ${runs:-?} executions in ${wall} s, coverage ${cov:-?} edges (${ft:-?} features), corpus ${corp:-?} inputs; no crash" \
      >"$build/$name.summary"
  else
    {
      echo "fuzz $name: FAILED (exit $rc) after ${runs:-?} executions in ${wall} s; input in $build/crashes/, log $log"
      grep -E 'ERROR|SUMMARY|runtime error' "$log" | head -5
    } >"$build/$name.summary"
    return 1
  fi
}

pids=()
for name in "$@"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_one "$name" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
for name in "$@"; do cat "$build/$name.summary"; done
exit $status
