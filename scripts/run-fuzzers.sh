#!/usr/bin/env bash
# Runs each libFuzzer target for a set time on its corpus and prints what it did: executions,
# coverage (libFuzzer's cov: edges and ft: features), corpus size. Exits 1 if any found a crash.
set -uo pipefail
build=$1
seconds=$2
shift 2
root="$(cd "$(dirname "$0")/.." && pwd)"
status=0
mkdir -p "$build/crashes"
for name in "$@"; do
  work="$build/corpus/$name"
  mkdir -p "$work"
  log="$build/$name.log"
  # The seeds stay as committed; what the fuzzer adds goes to the working corpus.
  "$build/fuzz/${name}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/crashes/$name-" "$work" "$root/fuzz/corpus/$name" \
    >"$log" 2>&1
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*')
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*')
  corp=$(echo "$last" | grep -o 'corp: [0-9]*' | grep -o '[0-9]*')
  if [ $rc -eq 0 ]; then
    echo "fuzz $name: ${runs:-?} executions in ${seconds} s, coverage ${cov:-?} edges (${ft:-?} features), corpus ${corp:-?} inputs; no crash"
  else
    echo "fuzz $name: FAILED (exit $rc) after ${runs:-?} executions; input in $build/crashes/, log $log"
    grep -E 'ERROR|SUMMARY|runtime error' "$log" | head -5
    status=1
  fi
done
exit $status
