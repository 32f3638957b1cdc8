#!/usr/bin/env bash
# Installs the dependencies, builds btcheck (Release), simulates a bundled example and installs
# the Python module for Debian's python3 (tools/install-python.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBTCHECK_BUILD_TESTS=OFF -DBTCHECK_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target btcheck
set +e
build/release/btcheck simulate fixtures/sim/kitchen/bad_logic.xml \
  --domain fixtures/sim/kitchen/domain.pddl --task fixtures/sim/kitchen/task.pddl \
  --vary "(door-open)" --trace
status=$?
set -e
# The example is a tree that fails in one of its two initial states: exit 1 is expected.
[ "$status" -eq 1 ] || { echo "unexpected exit code $status" >&2; exit 1; }
echo "(btcheck exited with 1: the tree is not good — as expected for this example)"
# The Python module, importable by Debian's python3 from any folder (docs/python.md).
tools/install-python.sh /usr/bin/python3
