#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages only), configures and builds Horde.
#   scripts/setup.sh [BUILD_DIR] [extra cmake args...]
# Run as root on a fresh machine; on a machine that has everything it only builds.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${1:-build}
shift || true

packages=(build-essential cmake ninja-build pkg-config git
          libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libyaml-cpp-dev liblua5.4-dev chromium gnuplot-nox
          nlohmann-json3-dev libsqlite3-dev
          python3-dev python3-pybind11 python3-numpy python3-pandas python3-yaml python3-pytest
          python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: missing packages and not root; run as root or: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja "$@"
fi
cmake --build "$build_dir" -j "$(nproc)"
