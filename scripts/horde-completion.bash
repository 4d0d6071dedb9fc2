# Bash completion for the horde program: subcommands, their options, config files and folders,
# and the key paths of the config on the line (from `horde list keys CONFIG`), as key=, ~key
# and +key=. Installed as share/bash-completion/completions/horde; or, from a source tree:
#   source scripts/horde-completion.bash
# It needs nothing but bash (no bash-completion helpers).

# The subcommands and the options each takes: the rows of apps/horde/commands.cpp (the table
# every other list of them comes from; tests/apps/completion_table_test.cpp checks these).
_horde_commands="run sweep run-cell report evaluate plot check print-config diff list help"
_horde_sections="learners policies questions answers features environments run keys"
# -g: bash-completion sources this file inside a function.
declare -gA _horde_options=(
  [run]="--out --resume --threads --quiet -m --jobs --help"
  [sweep]="--jobs --out --resume --emit -m --help"
  [run-cell]="--index --help"
  [report]="--out --help"
  [evaluate]="--games --first-game --policy --agents-from --out --help"
  [plot]="--out --metric --help"
  [check]="--help"
  [print-config]="--provenance --help"
  [diff]="--side --help"
  [list]="--help"
  [help]=""
)

# Appends to COMPREPLY the config files (YAML, Lua) and folders that start with $1.
_horde_config_files() {
  local IFS=$'\n' ext
  COMPREPLY+=($(compgen -d -- "$1"))
  for ext in yaml yml lua; do COMPREPLY+=($(compgen -f -X "!*.$ext" -- "$1")); done
}

# Appends to COMPREPLY the key paths of config $2 (program $1) that complete $3, with their
# override prefix (~ deletes, + and ++ add) and, but for ~, a trailing '='.
_horde_config_keys() {
  local program=$1 config=$2 cur=$3 prefix="" suffix="=" key
  case $cur in
    ++*) prefix="++" ;;
    +*) prefix="+" ;;
    '~'*) prefix="~" suffix="" ;;
  esac
  local IFS=$'\n'
  for key in $("$program" list keys "$config" 2>/dev/null); do
    [[ $prefix$key == "$cur"* ]] && COMPREPLY+=("$prefix$key$suffix")
  done
  ((${#COMPREPLY[@]})) && [[ -n $suffix ]] && compopt -o nospace 2>/dev/null
  return 0
}

_horde() {
  COMPREPLY=()
  local cur=${COMP_WORDS[COMP_CWORD]} prev=""
  ((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}
  local program=${COMP_WORDS[0]}
  if ((COMP_CWORD == 1)); then
    COMPREPLY=($(compgen -W "$_horde_commands --help --version" -- "$cur"))
    return 0
  fi
  local command=${COMP_WORDS[1]}

  # A value after key= (bash splits words at '='): free text.
  [[ $prev == "=" || $cur == "=" ]] && return 0
  # Option values.
  case $prev in
    --out | --resume | --agents-from)
      compopt -o filenames 2>/dev/null
      COMPREPLY=($(compgen -d -- "$cur"))
      return 0
      ;;
    --emit)
      compopt -o filenames 2>/dev/null
      COMPREPLY=($(compgen -f -- "$cur"))
      return 0
      ;;
    --metric)
      COMPREPLY=($(compgen -W "prediction td_error ude rupee" -- "$cur"))
      return 0
      ;;
    --side)
      COMPREPLY=($(compgen -W "a b both" -- "$cur"))
      return 0
      ;;
    --threads | --jobs | --games | --first-game | --index | --policy) return 0 ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "${_horde_options[$command]}" -- "$cur"))
    return 0
  fi

  # The positional words before the cursor (options' values and key=value words left out).
  local words=() i word
  for ((i = 2; i < COMP_CWORD; ++i)); do
    word=${COMP_WORDS[i]}
    case $word in
      --out | --resume | --agents-from | --threads | --jobs | --emit | --index | --metric | --side | --games | --first-game | --policy) ((++i)) ;;
      -*) ;;
      =) ((++i)) ;;
      *)
        # key (then '=' and the value), key=value or ~key: an override, not a positional word.
        [[ ${COMP_WORDS[i + 1]} == "=" || $word == *=* || $word == '~'* || $word == +* ]] || words+=("$word")
        ;;
    esac
  done

  case $command in
    help)
      ((COMP_CWORD == 2)) && COMPREPLY=($(compgen -W "$_horde_commands" -- "$cur"))
      ;;
    list)
      if ((${#words[@]} == 0)); then
        COMPREPLY=($(compgen -W "$_horde_sections" -- "$cur"))
      elif [[ ${words[0]} == keys && ${#words[@]} == 1 ]]; then
        compopt -o filenames 2>/dev/null
        _horde_config_files "$cur"
      elif [[ ${words[0]} == keys ]]; then
        _horde_config_keys "$program" "${words[1]}" "$cur"
      fi
      ;;
    run | sweep | check | print-config | diff)
      local needed=1
      [[ $command == diff ]] && needed=2
      if ((${#words[@]} < needed)); then
        compopt -o filenames 2>/dev/null
        _horde_config_files "$cur"
      else
        _horde_config_keys "$program" "${words[0]}" "$cur"
      fi
      ;;
    run-cell)
      compopt -o filenames 2>/dev/null
      local IFS=$'\n'
      COMPREPLY=($(compgen -d -- "$cur") $(compgen -f -X '!*.jsonl' -- "$cur"))
      ;;
    report | evaluate | plot)
      compopt -o filenames 2>/dev/null
      COMPREPLY=($(compgen -d -- "$cur"))
      ;;
  esac
  return 0
}

complete -F _horde horde
