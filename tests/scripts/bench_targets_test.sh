#!/usr/bin/env bash
# scripts/bench_targets.awk on fixed Google Benchmark JSON (learners.json, tile_coding.json):
# the table it prints, --strict's exit status, and its message and status for each bad input;
# then scripts/bench_targets.sh's own checks of its arguments (before it builds anything).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/../..
awk_script=$root/scripts/bench_targets.awk
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

check() {  # check NAME EXPECTED_STATUS EXPECTED_STDERR_PART -- command...
  local name=$1 status=$2 message=$3
  shift 4
  "$@" >"$scratch/out" 2>"$scratch/err"
  local got=$?
  if [ "$got" -ne "$status" ]; then
    echo "FAIL $name: exit status $got, expected $status"; cat "$scratch/err"; failures=$((failures + 1)); return
  fi
  if [ -n "$message" ] && ! grep -qF -- "$message" "$scratch/err"; then
    echo "FAIL $name: stderr lacks '$message':"; cat "$scratch/err"; failures=$((failures + 1)); return
  fi
  echo "ok   $name"
}

targets=$root/bench/targets.csv
check "table" 0 "" -- awk -v targets="$targets" -f "$awk_script" "$here/learners.json" "$here/tile_coding.json"
if ! diff -u "$here/expected_table.md" "$scratch/out"; then echo "FAIL table: output differs"; failures=$((failures + 1)); fi
check "strict exits 0 when all are met" 0 "" -- awk -v targets="$targets" -v strict=1 -f "$awk_script" \
  "$here/learners.json" "$here/tile_coding.json"
grep -qF "4 of 4 targets met" "$scratch/out" || { echo "FAIL all met: summary line"; failures=$((failures + 1)); }

# A target the GTD case misses: --strict exits 3.
sed 's/,8,BM_StraightforwardGTD/,4,BM_StraightforwardGTD/' "$targets" >"$scratch/missed.csv"
check "strict exits 3 on a missed target" 3 "" -- awk -v targets="$scratch/missed.csv" -v strict=1 -f "$awk_script" \
  "$here/learners.json" "$here/tile_coding.json"
grep -qF "3 of 4 targets met" "$scratch/out" || { echo "FAIL one missed: summary line"; failures=$((failures + 1)); }

# Bad input: each names the file and line, or what is missing, and exits 1.
check "missing case" 1 "no measurement of BM_TileCoder18x16 in the benchmark output" -- \
  awk -v targets="$targets" -f "$awk_script" "$here/learners.json"
printf '# comment\nlearners_bench,BM_GTDLambda/289,GTD,4\n' >"$scratch/short.csv"
check "targets line with 4 fields" 1 "short.csv:2: expected 5 comma-separated fields" -- \
  awk -v targets="$scratch/short.csv" -f "$awk_script" "$here/learners.json"
printf 'learners_bench,BM_GTDLambda/289,GTD,fast,\n' >"$scratch/word.csv"
check "target that is not a number" 1 "word.csv:1: target_us 'fast': expected a positive number of microseconds" -- \
  awk -v targets="$scratch/word.csv" -f "$awk_script" "$here/learners.json"
check "unreadable targets file" 1 "cannot read the targets file" -- \
  awk -v targets="$scratch/none.csv" -f "$awk_script" "$here/learners.json"
printf 'name,iterations,real_time,cpu_time,time_unit\n"BM_GTDLambda/289",10,6.6,6.6,us\n' >"$scratch/table.csv"
check "CSV instead of JSON" 1 "table.csv: no benchmark runs found: expected Google Benchmark JSON" -- \
  awk -v targets="$targets" -f "$awk_script" "$scratch/table.csv"
check "a failed benchmark" 1 "failed.json:20: BM_GTDLambda/289 failed: out of memory" -- \
  awk -v targets="$targets" -f "$awk_script" "$here/failed.json"
sed 's/"time_unit": "us"/"time_unit": "fortnight"/' "$here/tile_coding.json" >"$scratch/unit.json"
check "unknown time unit" 1 "time unit 'fortnight': expected ns, us, ms or s" -- \
  awk -v targets="$targets" -f "$awk_script" "$here/learners.json" "$scratch/unit.json"
sed '0,/"cpu_time": [0-9.]*/s//"cpu_time": "fast"/' "$here/learners.json" >"$scratch/word.json"
check "cpu_time that is not a number" 1 "cpu_time '\"fast\"' of BM_GTDLambda/289: expected a number" -- \
  awk -v targets="$targets" -f "$awk_script" "$scratch/word.json" "$here/tile_coding.json"

# The script's own input, rejected before it builds or measures anything.
check "repetitions 0" 2 "--repetitions '0': expected a positive integer" -- bash "$root/scripts/bench_targets.sh" --repetitions 0
check "min-time word" 2 "--min-time 'long': expected seconds" -- bash "$root/scripts/bench_targets.sh" --min-time long
check "cpu missing" 2 "--cpu '': expected a CPU number" -- bash "$root/scripts/bench_targets.sh" --cpu
check "unknown option" 2 "unknown option '--fast'" -- bash "$root/scripts/bench_targets.sh" --fast
mkdir -p "$scratch/core-only"
printf 'CMAKE_BUILD_TYPE:STRING=Release\nHORDE_CORE_ONLY:BOOL=ON\n' >"$scratch/core-only/CMakeCache.txt"
check "build without benchmarks" 1 "is configured without the benchmarks" -- bash "$root/scripts/bench_targets.sh" "$scratch/core-only"

[ "$failures" -eq 0 ] && echo "all bench_targets checks passed" || { echo "$failures bench_targets checks failed"; exit 1; }
