#!/usr/bin/env bash
# Counts the tests that need ../shared/fixtures/external (tests/shared_fixtures.hpp logs each
# one as "<test> ran" or "<test> skipped") and fails when ../shared is present but any of
# them skipped, or when none of them reported at all (the counting itself broke).
# Usage: tools/count-shared-tests.sh LOG BUILD-NAME
set -euo pipefail
log="$1"
build="$2"
cd "$(dirname "$0")/.."
ran=0
skipped=0
if [ -f "$log" ]; then
  ran=$(grep -c ' ran$' "$log" || true)
  skipped=$(grep -c ' skipped$' "$log" || true)
fi
if [ -d ../shared/fixtures/external ]; then
  echo "$build: tests that need ../shared: $ran ran, $skipped skipped (../shared is present)"
  if [ "$skipped" -ne 0 ] || [ "$ran" -eq 0 ]; then
    grep ' skipped$' "$log" || true
    echo "error: ../shared is present, so every test that needs it must run" >&2
    exit 1
  fi
else
  echo "$build: tests that need ../shared: $ran ran, $skipped skipped (../shared is absent)"
fi
