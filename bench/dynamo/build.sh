#!/usr/bin/env bash
# Builds DynamO's command-line tools (dynamod, dynarun), Release, one job, and the instrumented
# dynarun_count (counts neighbour-list cell transitions; never timed), as measured in README.md.
# Safe to re-run (skips what exists).
#   DYNAMO_GIT   a git directory of DynamO (https://github.com/toastedcrumpets/DynamO)
#   STATOR_GIT   a git directory of its submodule stator (https://github.com/toastedcrumpets/stator)
#   HERE         where sources, build and count go (default /tmp/riser-dynamo)
#   INSTALL=1    apt-get the packages first (as root)
set -euo pipefail
DYN_GIT="${DYNAMO_GIT:?set DYNAMO_GIT to a git directory of DynamO}"
STATOR_GIT="${STATOR_GIT:?set STATOR_GIT to a git directory of stator}"
DYNAMO_COMMIT=78d4ee1f                                   # the DynamO commit measured
STATOR_COMMIT=412aef6a83c843c497e3d61981eaebb136ad0236   # its extern/stator gitlink
HERE="${HERE:-/tmp/riser-dynamo}"
mkdir -p "$HERE"

# Packages (Debian 12). Never libboost-all-dev / libboost-dev: only versioned 1.81 components.
# Also needed: g++-12, cmake, libboost1.81-dev, libboost-system1.81-dev (riser's own).
if [ "${INSTALL:-0}" = 1 ]; then
  apt-get install -y --no-install-recommends libboost-program-options1.81-dev \
    libboost-filesystem1.81-dev libboost-test1.81-dev libboost-iostreams1.81-dev \
    libbz2-dev libeigen3-dev libjudy-dev
fi

# Sources: DynamO at DYNAMO_COMMIT + stator at its pinned commit. No source changes.
if [ ! -d "$HERE/src" ]; then
  mkdir -p "$HERE/src"
  git --git-dir="$DYN_GIT" archive "$DYNAMO_COMMIT" | tar -x -C "$HERE/src"
  rm -rf "$HERE/src/extern/stator"; mkdir -p "$HERE/src/extern/stator"
  git --git-dir="$STATOR_GIT" archive "$STATOR_COMMIT" | tar -x -C "$HERE/src/extern/stator"
fi

# Configure: Release = CMake's defaults -O3 -DNDEBUG, plus DynamO's -Wall -std=c++14 -pthread;
# libJudy found -> -DDYNAMO_JUDY (as upstream's Debian package), bzip2 -> -DDYNAMO_bzip2_support.
# The visualiser is off (and its GTK/GLEW/cairomm dependencies are absent anyway).
mkdir -p "$HERE/build"; cd "$HERE/build"
[ -f CMakeCache.txt ] || cmake ../src -DCMAKE_BUILD_TYPE=Release -DVISUALIZER_SUPPORT=OFF \
  -DCMAKE_CXX_COMPILER=g++-12 -DCMAKE_C_COMPILER=gcc-12
# Only the two tools (the default target would also build ~25 unit tests).
nice -n 10 make -j1 dynarun dynamod

# Instrumented dynarun: identical except globals/cells.cpp counts GCells::runEvent calls and
# prints "CELL_EVENTS n" to stderr at exit.
mkdir -p "$HERE/count"; cd "$HERE/count"
python3 - "$HERE/src/src/dynamo/dynamo/globals/cells.cpp" cells_count.cpp <<'EOF'
import sys
s = open(sys.argv[1]).read()
old = "  GCells::runEvent(Particle& part, const double)\n  {\n"
assert s.count(old) == 1
s = s.replace(old, old + "    ++cell_event_counter::count; // instrumentation (count build only)\n")
i = s.index("namespace dynamo {")
s = s[:i] + """#include <cstdio>
// Instrumentation for the counting build only: counts neighbour-list cell transitions.
namespace cell_event_counter {
  unsigned long long count = 0;
  struct Reporter { ~Reporter() { std::fprintf(stderr, "CELL_EVENTS %llu\\n", count); } } reporter;
}
""" + s[i:]
open(sys.argv[2], "w").write(s)
EOF
B="$HERE/build"
flag() { grep "^$1 =" "$B/CMakeFiles/dynamo.dir/flags.make" | cut -d= -f2-; }
# shellcheck disable=SC2046
nice -n 10 g++-12 $(flag CXX_DEFINES) $(flag CXX_INCLUDES) $(flag CXX_FLAGS) -c cells_count.cpp -o cells_count.o
cp "$B/libdynamo.a" libdynamo_count.a && ar d libdynamo_count.a cells.cpp.o
BL=/usr/lib/x86_64-linux-gnu
nice -n 10 g++-12 -O3 -DNDEBUG -rdynamic "$B/CMakeFiles/dynarun.dir/src/dynamo/programs/dynarun.cpp.o" \
  cells_count.o -o dynarun_count -lbz2 -lJudy libdynamo_count.a -lbz2 \
  $BL/libboost_filesystem.so.1.81.0 $BL/libboost_atomic.so.1.81.0 \
  $BL/libboost_program_options.so.1.81.0 $BL/libboost_system.so.1.81.0 -lJudy
echo "built: $B/dynamod $B/dynarun $HERE/count/dynarun_count"
