#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on the shipped default:
# Greedy-GQ(λ) learning Mountain Car, one line per episode, then a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
exec build/apps/horde-example-mountain-car "$@"
