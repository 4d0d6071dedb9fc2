#!/usr/bin/env bash
# Runs every bad-input and fault case of tests/robustness/cases/ through the real horde
# binary, each in a fresh copy of its folder, under a per-case timeout and an address-space
# limit, so that a regression fails (as a crash, a hang or a wrong message) instead of
# hanging or exhausting CI. Prints one line per case and the tally docs/RELIABILITY.md reports.
#
#   run_cases.sh HORDE CASES_DIR [NAME_FILTER]
#
# A case is a folder holding its input files and case.txt, one `key: value` per line:
#   what:    the hostile input and the issue section it comes from (shown on failure)
#   setup:   a shell command run first in the copy (e.g. to write a large file); repeatable
#   args:    the horde arguments (word-split by the shell; run in the copy)
#   exit:    the expected exit status
#   expect:  text that must appear in the output (stdout and stderr); repeatable
#   absent:  text that must not appear; repeatable
#   file:    PATH TEXT: the file PATH (in the copy) must contain TEXT; repeatable
#   missing: PATH: nothing may exist at PATH afterwards (e.g. no run folder); repeatable
#   kind:    located (default for exit 2: the message names FILE[:LINE[:COL]] or an override),
#            usage (a usage error without a file), or fault (a run that must fail cleanly)
#   seconds: the timeout (default 20)
set -u
horde=$(realpath "$1")
cases=$(realpath "$2")
filter=${3:-}
memory_kib=$((3 * 1024 * 1024))  # 3 GiB of address space: a memory bomb fails, it cannot thrash

pass=0 fail=0 crashes=0 hangs=0 located=0 usage=0 faults=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for dir in "$cases"/*/; do
  name=$(basename "$dir")
  [[ -n "$filter" && "$name" != *"$filter"* ]] && continue
  spec="$dir/case.txt"
  [[ -f "$spec" ]] || { echo "FAIL $name: no case.txt"; fail=$((fail + 1)); continue; }
  what="" args="" exit_expected="" kind="" seconds=20
  expects=() absents=() files=() setups=() missings=()
  while IFS= read -r line || [[ -n "$line" ]]; do
    [[ -z "$line" || "$line" == \#* ]] && continue
    key=${line%%:*}
    value=${line#*:}
    value=${value# }
    case "$key" in
      what) what=$value ;;
      setup) setups+=("$value") ;;
      args) args=$value ;;
      exit) exit_expected=$value ;;
      expect) expects+=("$value") ;;
      absent) absents+=("$value") ;;
      file) files+=("$value") ;;
      missing) missings+=("$value") ;;
      kind) kind=$value ;;
      seconds) seconds=$value ;;
      *) echo "FAIL $name: unknown key '$key' in case.txt"; fail=$((fail + 1)); continue 2 ;;
    esac
  done < "$spec"
  [[ -z "$kind" ]] && kind=$([[ "$exit_expected" == 2 ]] && echo located || echo fault)

  copy="$work/$name"
  cp -r "$dir" "$copy"
  problems=()
  for setup in "${setups[@]}"; do
    (cd "$copy" && bash -c "$setup") || problems+=("setup failed: $setup")
  done
  # shellcheck disable=SC2086  # args are word-split on purpose
  output=$(cd "$copy" && ulimit -v "$memory_kib" && timeout -s KILL "$seconds" "$horde" $args 2>&1)
  status=$?
  if [[ $status -eq 137 ]]; then
    problems+=("hung: killed after $seconds s")
    hangs=$((hangs + 1))
  elif [[ $status -gt 128 ]]; then
    problems+=("crashed: signal $((status - 128))")
    crashes=$((crashes + 1))
  elif [[ "$status" != "$exit_expected" ]]; then
    problems+=("exit status $status, expected $exit_expected")
  fi
  for text in "${expects[@]}"; do
    [[ "$output" == *"$text"* ]] || problems+=("missing: $text")
  done
  for text in "${absents[@]}"; do
    [[ "$output" == *"$text"* ]] && problems+=("present: $text")
  done
  for entry in "${files[@]}"; do
    path=${entry%% *}
    text=${entry#* }
    grep -qF -- "$text" "$copy/$path" 2>/dev/null || problems+=("$path does not contain: $text")
  done
  for path in "${missings[@]}"; do
    [[ -e "$copy/$path" ]] && problems+=("$path exists")
  done
  if [[ "$kind" == located ]] && ! grep -qE '^[^ :]+(:[0-9]+(:[0-9]+)?)?: error: |^override #[0-9]+ .*: error: ' <<<"$output"; then
    problems+=("no located error (FILE:LINE[:COL]: error: ...)")
  fi
  if [[ ${#problems[@]} -eq 0 ]]; then
    pass=$((pass + 1))
    case "$kind" in located) located=$((located + 1)) ;; usage) usage=$((usage + 1)) ;; *) faults=$((faults + 1)) ;; esac
    echo "ok   $name"
  else
    fail=$((fail + 1))
    echo "FAIL $name: $what"
    for p in "${problems[@]}"; do echo "       $p"; done
    echo "$output" | head -20 | sed 's/^/       | /'
  fi
  rm -rf "$copy"
done

echo "robustness: $((pass + fail)) cases, $pass passed, $fail failed;" \
     "located errors $located, usage errors $usage, clean failures $faults; crashes $crashes, hangs $hangs"
[[ $fail -eq 0 ]]
