#!/usr/bin/env bash
# Measures the speed targets of bench/targets.csv on this machine and prints, per case, what
# this code reaches, the straightforward version of the same run, and whether the target is
# met (a Markdown table, as in docs/PERFORMANCE.md).
#   scripts/bench_targets.sh [BUILD_DIR] [--repetitions N] [--min-time SECONDS] [--cpu K] [--strict]
# Builds the two benchmark programs first (a fresh BUILD_DIR goes through scripts/setup.sh).
# Runs pinned to CPU K (default 0) when taskset exists. Exit status: 0 when every case was
# measured, met or not; with --strict, 3 when a target is missed; 1 or 2 on errors.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: scripts/bench_targets.sh [BUILD_DIR] [--repetitions N] [--min-time SECONDS] [--cpu K] [--strict]" >&2; exit 2; }
build_dir=build repetitions=3 min_time=0.3 cpu=0 strict=0
while (($#)); do
  case $1 in
    --repetitions) [[ ${2-} =~ ^[1-9][0-9]*$ ]] || { echo "bench_targets: --repetitions '${2-}': expected a positive integer" >&2; exit 2; }
                   repetitions=$2; shift 2 ;;
    --min-time) [[ ${2-} =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "bench_targets: --min-time '${2-}': expected seconds, e.g. 0.3" >&2; exit 2; }
                min_time=$2; shift 2 ;;
    --cpu) [[ ${2-} =~ ^[0-9]+$ ]] || { echo "bench_targets: --cpu '${2-}': expected a CPU number" >&2; exit 2; }
           cpu=$2; shift 2 ;;
    --strict) strict=1; shift ;;
    -h|--help) usage ;;
    -*) echo "bench_targets: unknown option '$1'" >&2; usage ;;
    *) build_dir=$1; shift ;;
  esac
done

targets=bench/targets.csv
if [ ! -f "$build_dir/CMakeCache.txt" ]; then scripts/setup.sh "$build_dir"; fi
if grep -qE '^(HORDE_BUILD_BENCH:BOOL=OFF|HORDE_CORE_ONLY:BOOL=ON)$' "$build_dir/CMakeCache.txt"; then
  echo "bench_targets: $build_dir is configured without the benchmarks (HORDE_BUILD_BENCH=OFF or HORDE_CORE_ONLY=ON);" \
       "pass another build folder, or reconfigure it with -DHORDE_BUILD_BENCH=ON -DHORDE_CORE_ONLY=OFF" >&2
  exit 1
fi
programs=$(awk -F, '!/^[ \t]*(#|$)/ { print $1 }' "$targets" | sort -u)
# shellcheck disable=SC2086  # program names are single words
cmake --build "$build_dir" --target $programs
type=$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build_dir/CMakeCache.txt")
[ "$type" = Release ] || echo "bench_targets: warning: $build_dir is a '$type' build; the targets are for Release" >&2

pin=()
if command -v taskset >/dev/null; then pin=(taskset -c "$cpu"); fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for program in $programs; do
  binary=$build_dir/bench/$program
  [ -x "$binary" ] || { echo "bench_targets: $binary was not built (configure with -DHORDE_BUILD_BENCH=ON)" >&2; exit 1; }
  # Exactly the benchmarks the targets name: baselines and cases of this program.
  filter=$(awk -F, -v p="$program" '!/^[ \t]*(#|$)/ && $1 == p { print $2; if ($5 != "") print $5 }' "$targets" |
           sort -u | paste -sd'|')
  echo "bench_targets: running $program ($repetitions repetitions)" >&2
  "${pin[@]}" "$binary" --benchmark_filter="^($filter)\$" --benchmark_repetitions="$repetitions" \
    --benchmark_min_time="$min_time" --benchmark_format=json >"$out/$program.json" 2>"$out/$program.log" || {
    cat "$out/$program.log" >&2
    echo "bench_targets: $program failed" >&2
    exit 1
  }
done

model=$(sed -n 's/^model name[ \t]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
echo "Machine: ${model:-unknown CPU}, $(nproc) CPUs${pin:+, pinned to CPU $cpu}; commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown); $(date -u '+%Y-%m-%d %H:%M UTC')"
echo
awk -v targets="$targets" -v strict="$strict" -f scripts/bench_targets.awk "$out"/*.json
