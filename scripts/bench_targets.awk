# Prints the targets table (Markdown) from Google Benchmark JSON output (scripts/bench_targets.sh).
# Usage: awk -v targets=FILE -f bench_targets.awk JSON...
#   FILE: lines "program,benchmark,case,target_us,baseline" ('#' comments, blank lines allowed).
#   JSON: --benchmark_format=json output (any number of repetitions), one file per program.
# Exit status: 0 when every case was measured (met or not), 1 on bad input or a missing case.
# With -v strict=1, also 3 when a target is missed.

function fail(where, what) {
  printf "bench_targets: %s: %s\n", where, what > "/dev/stderr"
  failed = 1
  exit 1
}

function to_us(value, unit, where) {
  if (unit == "ns") return value / 1000
  if (unit == "us") return value
  if (unit == "ms") return value * 1000
  if (unit == "s") return value * 1000000
  fail(where, "time unit '" unit "': expected ns, us, ms or s")
}

function read_targets(   line, n, f, k, where) {
  n = 0
  while ((getline line < targets) > 0) {
    ++n
    where = targets ":" n
    if (line ~ /^[ \t]*(#|$)/) continue
    k = split(line, f, ",")
    if (k != 5) fail(where, "expected 5 comma-separated fields (program,benchmark,case,target_us,baseline), found " k)
    if (f[2] == "") fail(where, "empty benchmark name")
    if (f[4] !~ /^[0-9]+(\.[0-9]+)?$/ || f[4] + 0 <= 0) fail(where, "target_us '" f[4] "': expected a positive number of microseconds")
    ++cases
    bench[cases] = f[2]; label[cases] = f[3]; target[cases] = f[4] + 0; baseline[cases] = f[5]
  }
  if (n == 0) fail(targets, "cannot read the targets file, or it is empty")
  close(targets)
  if (cases == 0) fail(targets, "no targets in the file")
}

BEGIN {
  if (targets == "") fail("bench_targets.awk", "no targets file: pass -v targets=FILE")
  read_targets()
}

# One benchmark run per JSON object: "name" opens it, "time_unit" (after "cpu_time") ends it.
FNR == 1 { if (NR > 1) check_file(); seen = 0 }

function check_file() { if (!seen) fail(previous, "no benchmark runs found: expected Google Benchmark JSON (--benchmark_format=json)") }

function string_value(line,   v) {  # the value of a line  "key": "value",
  v = line
  sub(/^[^:]*:[ \t]*"/, "", v)
  sub(/",?[ \t]*$/, "", v)
  return v
}

{ previous = FILENAME; where = FILENAME ":" FNR }

/^[ \t]*"name":/ { name = string_value($0); run_type = ""; cpu = ""; seen = 1; next }
/^[ \t]*"run_type":/ { run_type = string_value($0); next }
/^[ \t]*"error_message":/ { fail(where, name " failed: " string_value($0)) }
/^[ \t]*"cpu_time":/ {
  cpu = $0
  sub(/^[^:]*:[ \t]*/, "", cpu)
  sub(/,[ \t]*$/, "", cpu)
  if (cpu !~ /^[0-9.eE+-]+$/) fail(where, "cpu_time '" cpu "' of " name ": expected a number")
  next
}
/^[ \t]*"time_unit":/ {
  if (name == "" || cpu == "") fail(where, "time_unit without a preceding name and cpu_time")
  if (run_type != "aggregate") {  # the script takes its own statistics
    t = to_us(cpu + 0, string_value($0), where)
    ++runs[name]
    time[name, runs[name]] = t
  }
  name = ""
  next
}

function median(name,   n, i, j, v, a) {
  n = runs[name]
  for (i = 1; i <= n; ++i) a[i] = time[name, i]
  for (i = 2; i <= n; ++i) {  # insertion sort: a handful of repetitions
    v = a[i]
    for (j = i - 1; j >= 1 && a[j] > v; --j) a[j + 1] = a[j]
    a[j + 1] = v
  }
  lowest = a[1]; highest = a[n]
  return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
}

function number(x) { return x >= 100 ? sprintf("%.0f", x) : (x >= 10 ? sprintf("%.1f", x) : sprintf("%.2f", x)) }  # 3 digits

END {
  if (failed) exit 1
  if (NR > 0) check_file()
  for (c = 1; c <= cases; ++c) {
    if (!(bench[c] in runs)) fail(targets, "no measurement of " bench[c] " in the benchmark output")
    if (baseline[c] != "" && !(baseline[c] in runs)) fail(targets, "no measurement of " baseline[c] " in the benchmark output")
  }
  print "| case | this code: median [range] | straightforward | speed-up | target | met |"
  print "|---|---|---|---|---|---|"
  missed = 0
  for (c = 1; c <= cases; ++c) {
    m = median(bench[c])
    range = runs[bench[c]] > 1 ? " [" number(lowest) "–" number(highest) "]" : ""
    base = "–"; ratio = "–"
    if (baseline[c] != "") {
      b = median(baseline[c])
      base = number(b) " µs"
      ratio = sprintf("%.1f×", b / m)
    }
    met = m <= target[c] ? "yes" : "**no**"
    if (m > target[c]) ++missed
    printf "| %s | %s µs%s | %s | %s | ≤ %s µs | %s |\n", label[c], number(m), range, base, ratio, target[c], met
  }
  printf "%d of %d targets met (median of %d repetitions, CPU time per call).\n", cases - missed, cases, runs[bench[1]]
  if (strict && missed) exit 3
}
