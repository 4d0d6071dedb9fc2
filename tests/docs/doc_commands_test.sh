#!/usr/bin/env bash
# The docs work as written: every command of README.md, docs/TUTORIAL.md, dsl/README.md and
# soccer/README.md is run, in order, from a fresh copy of the project root (a folder holding
# links to configs/ and scripts/, and build/apps/ with the programs under test), and must exit 0.
#   doc_commands_test.sh SOURCE_DIR HORDE HORDE_SOCCER_MATCH [DOC.md ...]
#
# The convention (also in README.md, "Docs that are tested"):
#   ```sh        a block of commands, run one line at a time (a line ending in \ continues);
#                `<time>` stands for the one run folder a previous command made.
#   ```text      a synopsis or an output: not run.
#   A marker comment on the line just above a block changes what is done with it:
#   <!-- doc-test: file PATH -->   the (yaml, lua) block is the file PATH, written before what follows
#   <!-- doc-test: args ARGS -->   ARGS are added to each horde command of the block that takes
#                                  overrides (short runs: run.episodes=3, environment.games=2)
#   <!-- doc-test: exit N -->      the commands of the block exit with status N (diff: 1)
#   <!-- doc-test: skip REASON --> not run (it builds, or runs the whole suite); REASON is required
# Relative Markdown links of the docs must point at files inside the repository.
set -uo pipefail
src=$(cd "$1" && pwd)
horde=$2
match=$3
shift 3
docs=("$@")
((${#docs[@]})) || docs=(README.md docs/TUTORIAL.md dsl/README.md soccer/README.md)

sandbox=$(mktemp -d "${TMPDIR:-/tmp}/horde_docs.XXXXXX")
trap 'rm -rf "$sandbox"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# The fresh root: the shipped configs and scripts, and build/apps/ wrappers that run the programs
# under test with the block's ARGS (to the subcommands that take overrides, and not to --resume).
ln -s "$src/configs" "$sandbox/configs"
ln -s "$src/scripts" "$sandbox/scripts"
mkdir -p "$sandbox/build/apps"
cat >"$sandbox/build/apps/horde" <<EOF
#!/usr/bin/env bash
case "\${1:-}" in run | sweep | check | print-config | diff)
  [[ " \$* " == *" --resume "* ]] || set -- "\$@" \${HORDE_DOC_ARGS:-} ;;
esac
exec "$horde" "\$@"
EOF
cat >"$sandbox/build/apps/horde-soccer-match" <<EOF
#!/usr/bin/env bash
[[ "\${1:-}" == teams ]] || set -- "\$@" \${HORDE_DOC_ARGS:-}
exec "$match" "\$@"
EOF
chmod +x "$sandbox/build/apps/horde" "$sandbox/build/apps/horde-soccer-match"

# run_command WHERE COMMAND ARGS STATUS: COMMAND through bash in the sandbox, which must exit STATUS.
run_command() {
  local where=$1 command=$2 args=$3 status=$4
  command=${command//<time>/*}
  local out code began=$EPOCHREALTIME
  out=$(cd "$sandbox" && HORDE_DOC_ARGS=$args timeout 120 bash -c "$command" 2>&1)
  code=$?
  local took
  took=$(awk -v a="$began" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
  if ((code != status)); then
    fail "$where: exit $code (expected $status): $command"
    printf '%s\n' "$out" | tail -n 15 | sed 's/^/    /'
  else
    echo "ok   $where (${took} s): $command${args:+   [+ $args]}"
  fi
}

# check_links DOC: every relative link [text](path) of DOC names a file of the repository.
check_links() {
  local doc=$1 n=0 line target
  while IFS= read -r line; do
    n=$((n + 1))
    while [[ $line =~ \]\(([^\)]+)\) ]]; do
      target=${BASH_REMATCH[1]%%#*}
      line=${line#*"${BASH_REMATCH[0]}"}
      [[ $target =~ ^[a-z]+: || -z $target ]] && continue
      local resolved
      resolved=$(realpath -m "$src/$(dirname "$doc")/$target")
      if [[ $resolved != "$src"/* || ! -e $resolved ]]; then
        fail "$doc:$n: the link '$target' points outside the repository or at nothing"
      fi
    done
  done <"$src/$doc"
}

# run_doc DOC: its blocks, in order.
run_doc() {
  local doc=$1 n=0 line marker="" fence="" start=0 body=() pending=""
  while IFS= read -r line; do
    n=$((n + 1))
    if [[ -z $fence ]]; then
      if [[ $line =~ ^\<\!--\ doc-test:\ (.*)\ --\>$ ]]; then
        marker=${BASH_REMATCH[1]}
      elif [[ $line =~ ^\`\`\`([a-z]*)$ ]]; then
        fence=${BASH_REMATCH[1]:-none}
        start=$n
        body=()
      else
        marker=""
      fi
      continue
    fi
    if [[ $line != '```' ]]; then
      body+=("$line")
      continue
    fi
    # The block [start, n] ends here.
    local kind=${marker%% *} value=${marker#* } where="$doc:$start"
    [[ $kind == "$marker" ]] && value=""
    case $kind in
      file)
        mkdir -p "$sandbox/$(dirname "$value")"
        printf '%s\n' "${body[@]}" >"$sandbox/$value"
        echo "file $where: $value"
        ;;
      skip)
        [[ -n $value ]] || fail "$where: 'doc-test: skip' needs a reason"
        echo "skip $where: $value"
        ;;
      "" | args | exit)
        if [[ $fence == sh ]]; then
          local args="" status=0 command="" item
          [[ $kind == args ]] && args=$value
          [[ $kind == exit ]] && status=$value
          for item in "${body[@]}"; do
            if [[ $item == *\\ ]]; then
              command+="${item%\\} "
              continue
            fi
            command+=$item
            [[ -n ${command// /} && ! $command =~ ^[[:space:]]*# ]] && run_command "$where" "$command" "$args" "$status"
            command=""
          done
        elif [[ -n $kind ]]; then
          fail "$where: 'doc-test: $kind' on a block that is not \`\`\`sh"
        fi
        ;;
      *) fail "$where: unknown marker 'doc-test: $marker'" ;;
    esac
    [[ $fence == none ]] && fail "$where: a block without a language (\`\`\`sh to run it, \`\`\`text not to)"
    fence=""
    marker=""
  done <"$src/$doc"
}

for doc in "${docs[@]}"; do
  check_links "$doc"
  run_doc "$doc"
done
if ((failures)); then
  echo "doc_commands_test: $failures failure(s)"
  exit 1
fi
echo "doc_commands_test: ok"
