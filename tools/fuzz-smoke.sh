#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/testing.md "Fuzzing") with clang into build/fuzz and
# runs each for a short time (FUZZ_SECONDS, default 20) from its seeds (fuzz/collect-seeds.sh)
# and its regression inputs (fixtures/fuzz/<target>/), which are first replayed one by one.
# Fails on any finding: a crash, a sanitizer report, an exception other than InputError, a
# timeout (10 s per input) or more than 2 GB of memory. Findings go to build/fuzz/findings/.
# FUZZ_TARGETS="tree_xml pddl" runs only those.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-20}"
targets=(${FUZZ_TARGETS:-tree_xml domain_json pddl bddl besim_task llm_answer codebt_rules score_rows plan_file script})
cxx="${FUZZ_CXX:-clang++}"
command -v "$cxx" >/dev/null || { echo "fuzz-smoke: $cxx not found (tools/install-deps.sh)" >&2; exit 1; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1 -g without NDEBUG: assertions stay on.
cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER="$cxx" -DBTCHECK_FUZZ=ON -DBTCHECK_BUILD_TESTS=OFF \
  -DBTCHECK_BUILD_BENCH=OFF -DBTCHECK_LTO=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" "${launcher[@]}" >/dev/null
cmake --build build/fuzz --target btcheck_fuzzers -j"$(nproc)"
fuzz/collect-seeds.sh build/fuzz/seeds >/dev/null

dict_of() {
  case "$1" in
    tree_xml) echo xml ;;
    pddl | bddl | plan_file) echo pddl ;;
    codebt_rules) echo python ;;
    script) echo script ;;
    *) echo json ;;
  esac
}
# The embedded CPython interpreter is never finalised: what it holds at exit is not a leak.
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
findings="$PWD/build/fuzz/findings"
mkdir -p "$findings"
failed=()
for t in "${targets[@]}"; do
  bin="build/fuzz/fuzz/fuzz_$t"
  regressions="fixtures/fuzz/$t"
  mkdir -p "$regressions"
  log="build/fuzz/smoke-$t.log"
  status=ok
  : >"$log"
  inputs=("$regressions"/*)
  if [ -e "${inputs[0]}" ] &&
     ! "$bin" -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$findings/$t-" "${inputs[@]}" >>"$log" 2>&1; then
    status="regression input failed"
  else
    corpus="build/fuzz/smoke/$t"
    rm -rf "$corpus"
    mkdir -p "$corpus"
    "$bin" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -dict="fuzz/dicts/$(dict_of "$t").dict" -artifact_prefix="$findings/$t-" \
      "$corpus" "build/fuzz/seeds/$t" "$regressions" >>"$log" 2>&1 || status="finding"
  fi
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
  echo "fuzz-smoke: $t: $status (${execs:-?} runs; log $log)"
  if [ "$status" != ok ]; then
    failed+=("$t")
    grep -E -A30 'ERROR|finding|SUMMARY|Test unit written' "$log" | head -60 >&2 || tail -40 "$log" >&2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz-smoke: findings in: ${failed[*]} (inputs in $findings)" >&2
  exit 1
fi
