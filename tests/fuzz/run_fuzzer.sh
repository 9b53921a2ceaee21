#!/usr/bin/env bash
# Runs one libFuzzer target for RUNS inputs: first every regression input (each must pass), then
# fuzzing from the seeds. A crash is kept in WORK as crash-* with what to do with it.
#   run_fuzzer.sh FUZZER RUNS WORK SEEDS REGRESSIONS   (SEEDS: directories, ':' between them)
set -euo pipefail
fuzzer=$1 runs=$2 work=$3 seeds=$4 regressions=$5
rm -rf "$work" && mkdir -p "$work/corpus"
name=$(basename "$fuzzer")
# A target with no regression input yet has no directory for it (git keeps no empty ones).
IFS=: read -ra seed_dirs <<<"$seeds"
dirs=("$work/corpus" "${seed_dirs[@]}")
inputs=()
if [ -d "$regressions" ]; then
  dirs+=("$regressions")
  inputs=("$regressions"/*)
fi
if [ ${#inputs[@]} -gt 0 ] && [ -e "${inputs[0]}" ]; then
  "$fuzzer" -runs=0 "${inputs[@]}" >"$work/regressions.log" 2>&1 ||
    { tail -30 "$work/regressions.log"; echo "FAIL: $name fails on a kept regression input" >&2; exit 1; }
  echo "$name: ${#inputs[@]} regression inputs pass"
fi
# New inputs go to the build tree's corpus; the seeds and regressions are only read.
if ! "$fuzzer" -runs="$runs" -seed=1 -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
     -artifact_prefix="$work/" "${dirs[@]}" >"$work/fuzz.log" 2>&1; then
  tail -40 "$work/fuzz.log"
  found=$(ls "$work"/crash-* "$work"/timeout-* "$work"/leak-* "$work"/oom-* 2>/dev/null | head -1)
  if [ -n "$found" ]; then
    echo "FAIL: $name crashed; the input is $found." >&2
    echo "      Fix it, then keep the input under $regressions/ so that it stays fixed." >&2
  else
    echo "FAIL: $name did not run (above)" >&2
  fi
  exit 1
fi
grep -E "^(#[0-9]+ +DONE|Done [0-9]+ runs)" "$work/fuzz.log" | tail -2
echo "$name: $runs inputs, no crash ($(ls "$work/corpus" | wc -l) new corpus entries in $work/corpus)"
