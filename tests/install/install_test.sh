#!/usr/bin/env bash
# The installed Horde works for a project of its own: `cmake --install` of this build into a
# fresh prefix (copies only: nothing of Horde is rebuilt), then tests/install/ configured with
# find_package(Horde) and built against it, and run on the installed random_walk.yaml. Also
# checks the installed layout and that a float/double mismatch does not link.
#   install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
work=$build/install-test
rm -rf "$work"
mkdir -p "$work"
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
prefix=$work/prefix
for f in bin/horde bin/horde-soccer-match include/horde/core/real.h include/horde/dsl/load_config.h \
         include/horde/soccer/game.h share/horde/configs/examples/random_walk.yaml \
         share/horde/configs/soccer/horde_3v3.yaml share/bash-completion/completions/horde; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
config=$(find "$prefix" -name HordeConfig.cmake)
[ -n "$config" ] || fail "no HordeConfig.cmake installed"
libs=$(find "$prefix" -name 'libhorde_*.a' | wc -l)
[ "$libs" -ge 6 ] || fail "expected the 7 libraries, found $libs"
"$prefix/bin/horde" --version | grep -q '^horde ' || fail "the installed horde does not run"
# The installed configs work from anywhere (here: the consumer's folder, not the source root).
(cd "$work" && "$prefix/bin/horde" check "$prefix/share/horde/configs/soccer/horde_3v3.yaml" >/dev/null) ||
  fail "the installed horde_3v3.yaml does not check"
# The man page, where help2man was found at configure time.
if grep -q '^HORDE_HELP2MAN:FILEPATH=/' "$build/CMakeCache.txt"; then
  man=$prefix/share/man/man1/horde.1
  [ -f "$man" ] || fail "help2man was found but no man page was installed"
  grep -q '^\.TH HORDE "1"' "$man" || fail "horde.1 is not a section 1 man page"
  grep -q 'list keys CONFIG' "$man" || fail "horde.1 lacks the usage lines of horde --help"
  grep -q '^\.SH "EXIT STATUS"' "$man" || fail "horde.1 lacks apps/horde/horde.h2m's sections"
fi

# The consumer, with the compiler (and launcher) of this build.
compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
launcher=$(sed -n 's/^CMAKE_CXX_COMPILER_LAUNCHER:[A-Z]*=//p' "$build/CMakeCache.txt")
configure() {  # configure DIR [cmake args]
  local dir=$1
  shift
  cmake -S "$src/tests/install" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_CXX_COMPILER="$compiler" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} "$@"
}
configure "$work/consumer" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "find_package(Horde) failed"; }
grep -q "Real = float" "$work/configure.log" || fail "Horde_REAL is not float"
cmake --build "$work/consumer" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the consumer did not build"; }
out=$("$work/consumer/consumer" "$prefix/share/horde/configs/examples/random_walk.yaml") || { echo "$out"; fail "the consumer failed"; }
echo "$out"
echo "$out" | grep -Eq '^3 demons, 320000 steps, Real of 4 bytes, v_behaviour\(4\) = 0\.(4[5-9]|5[0-5])' || fail "unexpected output"

# Asking for a double package from the float one is refused at find_package.
if configure "$work/double" -DHorde_REQUIRED_REAL=double >"$work/double.log" 2>&1; then
  fail "find_package(Horde) accepted Horde_REQUIRED_REAL=double"
fi
tr -s ' \n' ' ' <"$work/double.log" | grep -q "was built with Real = float, not double" ||
  { cat "$work/double.log"; fail "no clear message"; }

# Code compiled for double Real does not link against the float core.
configure "$work/mismatch" -DHORDE_TEST_MISMATCH=ON >"$work/mismatch.log" 2>&1 || { cat "$work/mismatch.log"; fail "configure"; }
if cmake --build "$work/mismatch" >"$work/mismatch-build.log" 2>&1; then
  fail "a double-Real program linked against the float Horde::core"
fi
grep -q "core_built_with_double_real" "$work/mismatch-build.log" || { cat "$work/mismatch-build.log"; fail "no link error naming the mismatch"; }
echo "install_test: ok"
