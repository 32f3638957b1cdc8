#!/usr/bin/env bash
# The robustness table of the README (issue 10, item 6): for every TAMP task of domains/tamp and
# every household activity of domains/household that the planner solves, generate the tree in
# each style (tamp, ppa, sequence) from the task's own plan, then `btcheck simulate --perturb`:
# each perturbable atom flipped once after each of ticks 1..TICKS, one perturbation per
# simulation. A TAMP task marks its perturbable atoms (`perturbable`); a household activity marks
# none, so the atoms its goal reads are flipped (a finished part undone, or done by someone else).
# The planner's state limit (not its time limit) decides which activities are solved, so the rows
# are the same on every machine.
# Each cell: the verdict without perturbation; the perturbations survived (the goal reached in
# every initial state) of all; the share of runs (perturbation x initial state) that reach it.
#
#   tools/robustness-table.sh [BTCHECK] [TICKS]      # default build/dev/btcheck, 20
set -euo pipefail
cd "$(dirname "$0")/.."
btcheck=${1:-build/dev/btcheck}
ticks=${2:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# cell TREE DOMAIN TASK [--perturbable ATOM ...]
cell() {
  local tree=$1 domain=$2 task=$3
  shift 3
  "$btcheck" simulate "$tree" -d "$domain" -t "$task" --perturb --perturb-ticks "$ticks" -j 1 \
    --no-hints --format json "$@" 2>/dev/null |
    python3 -c '
import json, sys
r = json.load(sys.stdin)
p = r["robustness"]
print("{} · {}/{} · {:.0f}%".format(r["verdict"], p["survived"], p["perturbations"],
                                   100.0 * p["good_runs"] / max(1, p["runs"])))'
}

# row NAME DOMAIN TASK [--perturbable ATOM ...]
row() {
  local name=$1 domain=$2 task=$3
  shift 3
  local dir="$work/$name"
  mkdir -p "$dir"
  if ! "$btcheck" generate --domain "$domain" --task "$task" --style tamp -o "$dir" \
    --max-seconds 0 --max-states 200000 >/dev/null 2>&1; then
    return 0  # not solved by the planner: no row
  fi
  "$btcheck" generate --domain "$domain" --task "$task" --style ppa -o "$dir" \
    --max-seconds 0 --max-states 200000 >/dev/null 2>&1
  "$btcheck" generate --domain "$domain" --task "$task" --style sequence -o "$dir" \
    --max-seconds 0 --max-states 200000 >/dev/null 2>&1
  printf '| %s | %s | %s | %s |\n' "$name" \
    "$(cell "$dir/task_level.xml" "$domain" "$task" "$@")" \
    "$(cell "$dir/ppa.xml" "$domain" "$task" "$@")" \
    "$(cell "$dir/sequence.xml" "$domain" "$task" "$@")"
}

echo "| task | tamp | ppa | sequence |"
echo "|---|---|---|---|"
for world in pick_place bartender; do
  for task in domains/tamp/$world/tasks/*.json; do
    row "$world/$(basename "$task" .json)" "domains/tamp/$world/domain.json" "$task"
  done
done
for task in domains/household/activities/*/task.json; do
  row "household/$(basename "$(dirname "$task")")" domains/household/domain.json "$task"
done
