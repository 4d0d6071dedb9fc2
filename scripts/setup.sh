#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages only), configures and builds Horde.
#   scripts/setup.sh [--main] [BUILD_DIR] [extra cmake args...]
# Without --main: every package (tests, benchmarks, Chromium for the replay test, help2man for
# the man page) and the whole build. With --main (scripts/run.sh): only what `horde run` needs,
# a first configuration without tests and benchmarks, and the `horde` target alone.
# Extra cmake args reconfigure an existing build folder (scripts/test.sh turns tests back on).
# Run as root on a fresh machine; on a machine that has everything it only builds.
set -euo pipefail
cd "$(dirname "$0")/.."

main_only=false
if [ "${1:-}" = --main ]; then
  main_only=true
  shift
fi
build_dir=${1:-build}
shift || true

# What the horde program needs to build and run (gnuplot draws its learning curves).
packages=(build-essential cmake ninja-build pkg-config git
          libeigen3-dev libyaml-cpp-dev liblua5.4-dev gnuplot-nox
          nlohmann-json3-dev libsqlite3-dev)
# What the tests, benchmarks, HTML replay test, man page and Python module need besides.
if ! $main_only; then
  packages+=(libgtest-dev libgmock-dev libbenchmark-dev chromium help2man
             python3-dev python3-pybind11 python3-numpy python3-pandas python3-yaml python3-pytest
             python3-matplotlib)
fi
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
  if $main_only; then
    cmake -S . -B "$build_dir" -G Ninja -DBUILD_TESTING=OFF "$@"
  else
    cmake -S . -B "$build_dir" -G Ninja "$@"
  fi
elif (($#)); then
  cmake -S . -B "$build_dir" "$@"
fi
if $main_only; then
  cmake --build "$build_dir" -j "$(nproc)" --target horde
else
  cmake --build "$build_dir" -j "$(nproc)"
fi
