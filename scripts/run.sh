#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on the shipped default config:
# a Greedy-GQ(λ) controller learning Mountain Car with predictive demons beside it. Extra
# arguments are passed to `horde run` (overrides such as run.seed=3, --threads 2, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
exec build/apps/horde run configs/examples/mountain_car.yaml "$@"
