#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on the shipped default config: the
# flagship soccer experiment at 3 vs 3 (configs/soccer/horde_3v3.yaml). Each of the two field
# players learns its role assignment with a Greedy-GQ(λ) role demon while 300 predictive
# demons learn beside it, off-policy, from the same decisions; 200 games, about a minute on one
# core. It prints the learned team's W/D/L and goal difference beside the hand-tuned roles on
# the same game seeds, where the run folder is, and writes its learning curve (PNG) there.
# Extra arguments go to `horde run` (overrides such as environment.games=50 run.seed=3,
# environment.opponents=scram_team, --threads 2, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only what the run needs: its packages and the horde target (no tests, benchmarks, Chromium).
scripts/setup.sh --main build
exec build/apps/horde run configs/soccer/horde_3v3.yaml run.plot=true "$@"
