#!/usr/bin/env bash
# A long fuzzing run of one target (docs/testing.md, "Fuzzing"): tools/fuzz-run.sh TARGET
# CPU_SECONDS. Runs build/fuzz/fuzz/fuzz_TARGET (built by tools/fuzz-smoke.sh) under nice -n 19
# until it has used CPU_SECONDS of CPU time (user + system, measured, not wall time), continuing
# the corpus build/fuzz/corpus/TARGET. libFuzzer runs in fork mode with one worker and goes on
# after a finding; findings are written to build/fuzz/findings/TARGET-*. The CPU time and runs of
# every round are appended to build/fuzz/long/TARGET.log.
set -euo pipefail
cd "$(dirname "$0")/.."
t="$1"
budget="$2"
case "$t" in
  tree_xml) dict=xml ;;
  pddl | bddl) dict=pddl ;;
  codebt_rules) dict=python ;;
  *) dict=json ;;
esac
mkdir -p build/fuzz/long/bin "build/fuzz/corpus/$t" build/fuzz/findings
[ -d "build/fuzz/seeds/$t" ] || fuzz/collect-seeds.sh build/fuzz/seeds >/dev/null
# A copy, so that rebuilding the target while it runs does not touch the running binary.
bin="build/fuzz/long/bin/fuzz_$t"
cp "build/fuzz/fuzz/fuzz_$t" "$bin"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
log="build/fuzz/long/$t.log"
used=0
while [ "$used" -lt "$budget" ]; do
  left=$((budget - used))
  round="build/fuzz/long/$t.round.log"
  /usr/bin/time -f '%U %S' -o build/fuzz/long/$t.time nice -n 19 "$bin" -fork=1 -ignore_crashes=1 \
    -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$left" -rss_limit_mb=2048 -timeout=10 \
    -dict="fuzz/dicts/$dict.dict" -artifact_prefix="build/fuzz/findings/$t-" \
    "build/fuzz/corpus/$t" "build/fuzz/seeds/$t" "fixtures/fuzz/$t" >"$round" 2>&1 || true
  read -r user sys <"build/fuzz/long/$t.time"
  cpu="$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%d", u + s }')"
  used=$((used + cpu))
  execs="$(grep -o '#[0-9]*' "$round" | tail -1 | tr -d '#')"
  crashes="$(grep -c 'deadly signal\|ERROR: AddressSanitizer\|ERROR: libFuzzer\|runtime error' "$round" || true)"
  echo "$(date -u +%FT%TZ) $t round: cpu ${user}u ${sys}s, runs ${execs:-?}, finding reports $crashes; total cpu ${used}s of $budget" | tee -a "$log"
  cat "$round" >>"build/fuzz/long/$t.full.log"
  [ "$cpu" -gt 0 ] || break
done
