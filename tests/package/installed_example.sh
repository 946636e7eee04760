#!/usr/bin/env bash
# Usage: installed_example.sh BUILD_DIR SOURCE_DIR LIBDIR CXX GENERATOR [CXXFLAGS]
# The package as a user gets it (docs/library.md): `cmake --install` of BUILD_DIR into a
# temporary prefix; examples/library configured against it with find_package(shipman) in a
# temporary build directory, built and run on the installed mariner.toml; its executable
# must not link PLplot (readelf -d, ldd) while the installed CLI does; the same program
# built with pkg-config gives the same output; find_package components behave; the code
# docs/library.md shows is the example's.
# CXXFLAGS: what the consumer needs to link a sanitizer build (empty otherwise).
set -u
build=$1; src=$2; libdir=$3; cxx=$4; generator=$5; cxxflags=${6:-}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { printf 'FAIL: %s\n' "$1"; [ -n "${2:-}" ] && [ -f "$2" ] && tail -40 "$2"; exit 1; }
unset DESTDIR

# 0. docs/library.md shows the example's code as it is.
code_block() { awk -v lang="$2" '$0 == "```" lang {on = 1; next} on && $0 == "```" {exit} on' "$1"; }
code_block "$src/docs/library.md" cpp | cmp -s - "$src/examples/library/main.cpp" ||
  fail "docs/library.md: the first cpp block is not examples/library/main.cpp"
code_block "$src/docs/library.md" cmake | cmp -s - "$src/examples/library/CMakeLists.txt" ||
  fail "docs/library.md: the first cmake block is not examples/library/CMakeLists.txt"

# 1. Install into the temporary prefix.
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || fail "cmake --install" "$tmp/install.log"
for f in "$libdir/libshipman_engine.a" "$libdir/libshipman_plots.a" include/shipman/prediction.hpp \
         include/shipman/io/ship_file.hpp include/shipman/study/study_plots.hpp bin/shipman \
         share/shipman/ships/mariner.toml "$libdir/cmake/shipman/shipmanConfig.cmake" \
         "$libdir/cmake/shipman/shipmanConfigVersion.cmake" "$libdir/pkgconfig/shipman-engine.pc" \
         "$libdir/pkgconfig/shipman-plots.pc"; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
cmp -s "$src/data/ships/mariner.toml" "$prefix/share/shipman/ships/mariner.toml" || fail "installed mariner.toml differs"
ship=$prefix/share/shipman/ships/mariner.toml
"$prefix/bin/shipman" check "$ship" >"$tmp/check.log" 2>&1 || fail "installed CLI: shipman check" "$tmp/check.log"

# 2. The example with CMake, against the installed package only (no package registry).
cmake -S "$src/examples/library" -B "$tmp/cmake" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/configure.log" 2>&1 || fail "configure the example" "$tmp/configure.log"
grep -q "^shipman_DIR:PATH=$prefix/" "$tmp/cmake/CMakeCache.txt" || fail "find_package(shipman) did not use the installed package"
grep -qi plplot "$tmp/cmake/CMakeCache.txt" && fail "COMPONENTS engine looked for PLplot"
cmake --build "$tmp/cmake" >"$tmp/build.log" 2>&1 || fail "build the example" "$tmp/build.log"
exe=$tmp/cmake/turning_circle
"$exe" "$ship" >"$tmp/out.txt" 2>"$tmp/err.txt" || fail "the example exited $?" "$tmp/err.txt"
cat "$tmp/out.txt"
# The default options' 35 deg port turn: tactical diameter 5.32 L, as `shipman imo` prints it.
grep -Eq '^tactical diameter +[0-9]+\.[0-9] m +5\.32 L$' "$tmp/out.txt" || fail "tactical diameter line" "$tmp/out.txt"
grep -Eq '^advance at 90 deg +[0-9]+\.[0-9] m +[0-9]+\.[0-9]{2} L$' "$tmp/out.txt" || fail "advance line" "$tmp/out.txt"

# 3. No PLplot in the engine-only program, directly or through a library; the CLI, which
#    plots, shows that the check sees it when it is there.
readelf -d "$exe" >"$tmp/readelf.txt" || fail "readelf -d"
grep -q NEEDED "$tmp/readelf.txt" || fail "readelf -d lists no NEEDED library" "$tmp/readelf.txt"
grep -i 'NEEDED.*plplot' "$tmp/readelf.txt" && fail "the example needs PLplot (readelf -d)"
ldd "$exe" >"$tmp/ldd.txt" 2>&1 || fail "ldd" "$tmp/ldd.txt"
grep -i plplot "$tmp/ldd.txt" && fail "the example loads PLplot (ldd)"
readelf -d "$prefix/bin/shipman" | grep -qi 'NEEDED.*plplot' || fail "the check is blind: bin/shipman shows no PLplot"

# 4. The same program with pkg-config.
export PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig
[ "$(pkg-config --modversion shipman-engine)" = 0.1.0 ] || fail "pkg-config --modversion shipman-engine"
pkg-config --libs shipman-engine | grep -qi plplot && fail "shipman-engine.pc brings PLplot"
pkg-config --libs shipman-plots | grep -q -- '-lshipman_plots .*-lshipman_engine .*-lplplot' ||
  fail "shipman-plots.pc: $(pkg-config --libs shipman-plots)"
mkdir "$tmp/pc"
# shellcheck disable=SC2046,SC2086  # word splitting of the flags is intended
"$cxx" -std=c++20 $cxxflags $(pkg-config --cflags shipman-engine) "$src/examples/library/main.cpp" \
    -o "$tmp/pc/turning_circle" $(pkg-config --libs shipman-engine) >"$tmp/pc.log" 2>&1 || fail "build with pkg-config" "$tmp/pc.log"
"$tmp/pc/turning_circle" "$ship" >"$tmp/pc.txt" 2>&1 || fail "the pkg-config build exited $?" "$tmp/pc.txt"
cmp -s "$tmp/out.txt" "$tmp/pc.txt" || fail "pkg-config build prints something else" "$tmp/pc.txt"
ldd "$tmp/pc/turning_circle" | grep -i plplot && fail "the pkg-config build loads PLplot"

# 5. find_package(shipman): components engine / plots / none / unknown; the version check.
cmake -S "$src/tests/package/components" -B "$tmp/components" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$tmp/components.log" 2>&1 || fail "components" "$tmp/components.log"
echo "OK: installed, found, built with CMake and pkg-config, ran; no PLplot"
