#!/usr/bin/env bash
# The offline check of a soccer series (paper §6): every learning agent's recorded experience
# (SERIES_DIR/experience_agent<slot>.hxp, written with run.record.trajectory=true) relearned by
# the replay environment with the series' own config into SERIES_DIR/offline/agent<slot>/; then
# the offline policy (horde evaluate --agents-from) and the online one (the series' last
# checkpoint) played frozen on the same held-out games, and compared:
# SERIES_DIR/offline/summary.json holds each side's W/D/L and mean goal difference, whether the
# games were identical and how many agents' offline weights equal the online ones bit for bit.
# For independent learners (environment.parameter_sharing: false, the paper's) the replay
# reproduces each agent's learning exactly, so both are expected: the script exits 0 when the
# games are identical, 1 when they are not, 2 on bad input (a series with parameter sharing,
# without recorded experience, not done, or with an offline/ folder already).
#   scripts/offline_relearn.sh SERIES_DIR [--games N] [--first-game G]
# HORDE names the horde binary (default build/apps/horde).
set -euo pipefail

usage() {
  echo "usage: scripts/offline_relearn.sh SERIES_DIR [--games N] [--first-game G]" >&2
  exit 2
}
fail() {  # STATUS MESSAGE
  echo "offline_relearn.sh: error: $2" >&2
  exit "$1"
}

horde=$(realpath "${HORDE:-build/apps/horde}")
[ -x "$horde" ] || fail 2 "$horde: no horde binary (build it, or set HORDE)"
[ $# -ge 1 ] || usage
series=${1%/}
shift
evaluate_options=()
games=100
first=1000000
while [ $# -gt 0 ]; do
  case "$1" in
    --games | --first-game)
      [ $# -ge 2 ] && [[ "$2" =~ ^[0-9]+$ ]] || fail 2 "$1: expected a whole number"
      [ "$1" = --games ] && games=$2 || first=$2
      evaluate_options+=("$1" "$2")
      shift 2
      ;;
    *) usage ;;
  esac
done

[ -f "$series/config.yaml" ] && [ -f "$series/status.json" ] || fail 2 "$series: not a run folder"
grep -q '"status": "done"' "$series/status.json" ||
  fail 2 "$series: the series is not done (its last checkpoint would not be what its experience ends with)"
grep -q '^  parameter_sharing: true' "$series/config.yaml" &&
  fail 2 "$series: its agents share one set of weights (environment.parameter_sharing: true); a replay relearns one agent's stream without its teammates' updates, so it has no offline counterpart"
[ -f "$series/experience_agent1.hxp" ] ||
  fail 2 "$series: no recorded experience (experience_agent1.hxp); run the series with run.record.trajectory=true"
offline="$series/offline"
[ ! -e "$offline" ] || fail 2 "$offline exists; remove it to check again"
mkdir -p "$offline"

# Relearn each agent's stream, slot by slot: the series' config with the replay environment,
# long enough for the whole file and checkpointed once, at its end.
folders=()
slot=1
while [ -f "$series/experience_agent$slot.hxp" ]; do
  file=$(realpath "$series/experience_agent$slot.hxp")
  out="$offline/agent$slot"
  if ! "$horde" run "$series/config.yaml" '~environment' "+environment={type: replay, file: '${file//\'/\'\'}'}" \
    run.steps=1000000000 run.checkpoint_every=1000000000 run.record.trajectory=false run.plot=false \
    --quiet --out "$out" >"$offline/agent$slot.log" 2>&1; then
    cat "$offline/agent$slot.log" >&2
    fail 1 "relearning agent $slot from $file failed (log: $offline/agent$slot.log)"
  fi
  echo "agent$slot: $(head -1 "$offline/agent$slot.log") ($out)"
  folders+=("$out")
  slot=$((slot + 1))
done
agents_from=$(IFS=,; echo "${folders[*]}")

# Both policies frozen on the same held-out games.
for side in online offline; do
  extra=()
  [ "$side" = offline ] && extra=(--agents-from "$agents_from")
  if ! "$horde" evaluate "$series" "${evaluate_options[@]}" "${extra[@]}" --out "$offline/evaluation_$side" \
    >"$offline/evaluation_$side.log" 2>&1; then
    cat "$offline/evaluation_$side.log" >&2
    fail 2 "the $side evaluation failed (log: $offline/evaluation_$side.log)"
  fi
done

# W/D/L and the mean goal difference of an evaluation's games.csv, as JSON fields.
tally() {
  awk -F, 'NR > 1 { n++; d += $5; if ($5 > 0) w++; else if ($5 == 0) t++; else l++ }
           END { printf "\"games\": %d, \"wins\": %d, \"draws\": %d, \"losses\": %d, \"mean_goal_difference\": %.6g",
                 n, w, t, l, n ? d / n : 0 }' "$1"
}
wdl() {
  awk -F, 'NR > 1 { n++; d += $5; if ($5 > 0) w++; else if ($5 == 0) t++; else l++ }
           END { printf "W/D/L %d/%d/%d  mean goal difference %+.2f (%d games)", w, t, l, n ? d / n : 0, n }' "$1"
}
online_games="$offline/evaluation_online/games.csv"
offline_games="$offline/evaluation_offline/games.csv"
identical=false
cmp -s "$online_games" "$offline_games" && identical=true
agents=${#folders[@]}
same_weights=$(grep -c '"weights_equal_online": true' "$offline/evaluation_offline/summary.json" || true)
cat >"$offline/summary.json" <<EOF
{
  "series": "$series",
  "agents": $agents,
  "first_game": $first,
  "games": $games,
  "online": {$(tally "$online_games")},
  "offline": {$(tally "$offline_games")},
  "games_identical": $identical,
  "agents_with_weights_equal_online": $same_weights
}
EOF
echo "offline check of $series: $agents agents relearned from their experience, games $first..$((first + games - 1)) frozen"
echo "  online:  $(wdl "$online_games")"
echo "  offline: $(wdl "$offline_games")"
echo "  games identical: $identical; offline weights bit-identical to the online ones: $same_weights of $agents agents"
echo "summary: $offline/summary.json"
[ "$identical" = true ] || exit 1
