#!/usr/bin/env bash
# Builds and runs the whole test suite twice: Release (with the Python module and its pytest
# suite, ctest's python_pytest), and Debug with AddressSanitizer and UndefinedBehaviorSanitizer
# (without the Python module), then builds the fuzz targets with clang and runs each briefly
# (tools/fuzz-smoke.sh). Fails when any test fails or a fuzz target finds anything.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
jobs="$(nproc)"
# Formatting is part of the build's contract (.clang-format).
git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
# Options are given explicitly: quickstart.sh configures the same folder without tests.
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBTCHECK_BUILD_TESTS=ON -DBTCHECK_BUILD_BENCH=ON -DBTCHECK_BUILD_PYTHON=ON >/dev/null
cmake --build build/release -j"$jobs"
shared_log="$PWD/build/release/shared-tests.log"
rm -f "$shared_log"
(cd build/release && BTCHECK_SHARED_LOG="$shared_log" ctest --output-on-failure --no-tests=error -j"$jobs")
tools/count-shared-tests.sh "$shared_log" Release
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Debug -DBTCHECK_SANITIZE=ON -DBTCHECK_BUILD_TESTS=ON -DBTCHECK_BUILD_BENCH=OFF -DBTCHECK_BUILD_PYTHON=OFF >/dev/null
cmake --build build/asan -j"$jobs"
shared_log="$PWD/build/asan/shared-tests.log"
rm -f "$shared_log"
(cd build/asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/../../tools/lsan.supp":print_suppressions=0 BTCHECK_SHARED_LOG="$shared_log" \
  ctest --output-on-failure --no-tests=error -j"$jobs")
tools/count-shared-tests.sh "$shared_log" "ASan+UBSan"
# A short run of every fuzz target from its seeds and regression inputs (docs/testing.md).
tools/fuzz-smoke.sh
