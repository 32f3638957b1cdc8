#!/usr/bin/env bash
# A long fuzzing run of one target (docs/testing.md, "Fuzzing"): tools/fuzz-run.sh TARGET
# CPU_SECONDS. Runs build/fuzz/fuzz/fuzz_TARGET (built by tools/fuzz-smoke.sh) under nice -n 19
# until the target has used CPU_SECONDS of CPU time in all its long runs together (user +
# system as measured by /usr/bin/time, not wall time; the running total is kept in
# build/fuzz/long/TARGET.cpu), continuing the corpus build/fuzz/corpus/TARGET. After a finding
# (written to build/fuzz/findings/TARGET-*) the run starts again on the grown corpus. Every
# round's CPU time and runs are appended to build/fuzz/long/TARGET.log. A file
# build/fuzz/long/STOP ends the rounds.
set -euo pipefail
cd "$(dirname "$0")/.."
t="$1"
budget="$2"
case "$t" in
  tree_xml) dict=xml ;;
  pddl | bddl | plan_file) dict=pddl ;;
  codebt_rules) dict=python ;;
  *) dict=json ;;
esac
long=build/fuzz/long
mkdir -p "$long/bin" "build/fuzz/corpus/$t" build/fuzz/findings "fixtures/fuzz/$t"
# One run per target at a time: they share the corpus and the CPU total.
exec 9>"$long/$t.lock"
flock -n 9 || { echo "fuzz-run: $t is running already" >&2; exit 0; }
[ -d "build/fuzz/seeds/$t" ] || fuzz/collect-seeds.sh build/fuzz/seeds >/dev/null
# A copy, so that rebuilding the target while it runs does not touch the running binary.
bin="$long/bin/fuzz_$t"
rm -f "$bin"
cp "build/fuzz/fuzz/fuzz_$t" "$bin"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
used="$(cat "$long/$t.cpu" 2>/dev/null || echo 0)"
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
idle=0
while below "$used" "$budget" && [ ! -e "$long/STOP" ] && [ "$idle" -lt 3 ]; do
  left="$(awk -v b="$budget" -v u="$used" 'BEGIN { printf "%d", b - u + 1 }')"
  round="$long/$t.round.log"
  /usr/bin/time -f '%U %S' -o "$long/$t.time" nice -n 19 "$bin" -max_total_time="$left" \
    -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -dict="fuzz/dicts/$dict.dict" \
    -artifact_prefix="build/fuzz/findings/$t-" \
    "build/fuzz/corpus/$t" "build/fuzz/seeds/$t" "fixtures/fuzz/$t" >"$round" 2>&1 || true
  read -r user sys < <(grep -v Command "$long/$t.time")
  used="$(awk -v t="$used" -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", t + u + s }')"
  echo "$used" >"$long/$t.cpu"
  # Three rounds in a row that end at once (a finding among the first inputs): stop.
  if below "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" 1; then
    idle=$((idle + 1))
  else
    idle=0
  fi
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$round" | grep -o '[0-9]*$' || true)"
  [ -n "$execs" ] || execs="$(grep -ao '^#[0-9]*' "$round" | tail -1 | tr -d '#')"
  finding="$(grep -a -m1 -o 'ERROR: [A-Za-z]*: [a-z -]*\|btcheck fuzz finding: .\{0,80\}\|runtime error: .\{0,80\}' "$round" || true)"
  echo "$(date -u +%FT%TZ) $t: cpu ${user}u ${sys}s, runs ${execs:-?}${finding:+, FINDING: $finding}; total cpu ${used}s of $budget" | tee -a "$long/$t.log"
  cat "$round" >>"$long/$t.full.log"
done
