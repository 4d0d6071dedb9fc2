#!/usr/bin/env bash
# scripts/horde-completion.bash in bash itself: COMP_WORDS/COMP_CWORD as bash sets them for a
# line being completed, then _horde, then COMPREPLY checked against what must (and must not)
# be offered: subcommands, options, config files, folders, sections and config keys.
#   completion_test.sh HORDE_BINARY SOURCE_DIR
set -uo pipefail
horde=$1
cd "$2"
source scripts/horde-completion.bash
failures=0

# complete WORD... : completes the last word of `horde WORD...` (an empty last word: a space typed).
complete_words() {
  COMP_WORDS=("$horde" "$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMP_LINE="${COMP_WORDS[*]}"
  COMP_POINT=${#COMP_LINE}
  _horde
}
# offers WORDS... -- EXPECTED... : every EXPECTED is in COMPREPLY.
offers() {
  local words=() w
  while [[ $1 != -- ]]; do words+=("$1"); shift; done
  shift
  complete_words "${words[@]}"
  for w in "$@"; do
    if ! printf '%s\n' "${COMPREPLY[@]}" | grep -qxF -- "$w"; then
      echo "FAIL: horde ${words[*]}<TAB> does not offer '$w'; offers: ${COMPREPLY[*]:0:20}"
      failures=$((failures + 1))
    fi
  done
}
# offers_not WORDS... -- UNEXPECTED... : no UNEXPECTED is in COMPREPLY.
offers_not() {
  local words=() w
  while [[ $1 != -- ]]; do words+=("$1"); shift; done
  shift
  complete_words "${words[@]}"
  for w in "$@"; do
    if printf '%s\n' "${COMPREPLY[@]}" | grep -qxF -- "$w"; then
      echo "FAIL: horde ${words[*]}<TAB> offers '$w'"
      failures=$((failures + 1))
    fi
  done
}
# offers_exactly WORDS... -- EXPECTED... : COMPREPLY is EXPECTED (in order).
offers_exactly() {
  local words=()
  while [[ $1 != -- ]]; do words+=("$1"); shift; done
  shift
  complete_words "${words[@]}"
  if [[ "${COMPREPLY[*]}" != "$*" ]]; then
    echo "FAIL: horde ${words[*]}<TAB> offers '${COMPREPLY[*]}', expected '$*'"
    failures=$((failures + 1))
  fi
}

mc=configs/examples/mountain_car.yaml
offers_exactly ru -- run run-cell
offers_exactly pr -- print-config
offers "" -- run sweep check diff list plot evaluate report --version --help
offers_exactly run --th -- --threads
offers_exactly print-config --p -- --provenance
offers_exactly list e -- environments
offers_exactly list r -- run
offers_exactly help d -- diff
offers run configs/examples/m -- "$mc"
offers_not run configs/examples/m -- configs/examples/baird.yaml
offers run configs/ex -- configs/examples
offers check configs/examples/n -- configs/examples/nexting.lua
offers diff "$mc" configs/examples/r -- configs/examples/random_walk.yaml
offers_exactly diff "$mc" "$mc" --s -- --side
offers_exactly diff "$mc" "$mc" --side "" -- a b both
offers diff "$mc" --side b configs/examples/r -- configs/examples/random_walk.yaml
# Keys of the config on the line: key=, ~key, +key=; demons by name.
offers run "$mc" run.se -- run.seed=
offers_exactly run "$mc" run.log.i -- run.log.interval=
offers run "$mc" demons.drive.answer.l -- demons.drive.answer.lambda=
offers_exactly check "$mc" '~run.record.t' -- '~run.record.trajectory'
offers run "$mc" run.steps = 10 --threads 2 run.ep -- run.episodes=
offers print-config "$mc" --provenance env -- environment= environment.type=
offers list keys "$mc" run.c -- run.checkpoint_every=
offers_exactly run "$mc" run.seed = "" --
offers_exactly run --threads "" --
offers run --resume "" -- configs
offers_not run --resume "" -- README.md
offers_exactly plot runs/x --metric t -- td_error
offers_exactly run "$mc" no.such.key --

if ((failures)); then
  echo "completion_test: $failures failure(s)"
  exit 1
fi
echo "completion_test: ok"
