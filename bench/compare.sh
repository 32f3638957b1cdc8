#!/bin/sh
# Compares two builds of btcheck_bench in one run: the binaries take turns (before, after,
# before, after, ...) REPS times each, so both see the same machine load, and the table gives
# each benchmark's median per binary.
#   bench/compare.sh BEFORE_BIN AFTER_BIN [REPS] [FILTER]
# FILTER defaults to the engine and exploration benchmarks. Times are medians of REPS runs:
# ns_per_node_tick (thread CPU time) for the tick benchmarks, wall time (real_time, as the
# simulate benchmarks use) for the rest, with process CPU time beside it.
set -eu
before=$1
after=$2
reps=${3:-5}
filter=${4:-'FlatSequence|FallbackChain|Simulate|CompileTree'}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
i=1
while [ "$i" -le "$reps" ]; do
  "$before" --benchmark_filter="$filter" --benchmark_format=json >"$out/before.$i.json" 2>/dev/null
  "$after" --benchmark_filter="$filter" --benchmark_format=json >"$out/after.$i.json" 2>/dev/null
  i=$((i + 1))
done
python3 - "$out" "$reps" <<'PY'
import json, statistics, sys
out, reps = sys.argv[1], int(sys.argv[2])
runs = {"before": {}, "after": {}}
order = []
for side in runs:
    for i in range(1, reps + 1):
        with open(f"{out}/{side}.{i}.json") as f:
            for b in json.load(f)["benchmarks"]:
                name = b["name"]
                if name not in order:
                    order.append(name)
                runs[side].setdefault(name, []).append(b)
def figure(samples):
    if "ns_per_node_tick" in samples[0]:
        return f'{statistics.median(s["ns_per_node_tick"] for s in samples):.2f} ns/node tick'
    unit = samples[0]["time_unit"]
    wall = statistics.median(s["real_time"] for s in samples)
    cpu = statistics.median(s["cpu_time"] for s in samples)
    return f"{wall:.3g} {unit} (CPU {cpu:.3g} {unit})"
print(f"| benchmark (medians of {reps}, interleaved) | before | after |")
print("|---|---|---|")
for name in order:
    b, a = runs["before"].get(name), runs["after"].get(name)
    if b and a:
        print(f"| `{name}` | {figure(b)} | {figure(a)} |")
# Wall-clock speed-up of 2 threads over 1, per side, for the benchmarks run on both.
for name in order:
    if "/threads:1/" not in name:
        continue
    two = name.replace("/threads:1/", "/threads:2/")
    for side in runs:
        if name in runs[side] and two in runs[side]:
            one_wall = statistics.median(s["real_time"] for s in runs[side][name])
            two_wall = statistics.median(s["real_time"] for s in runs[side][two])
            line = f"{side}: {name.split('/')[0]} 2 threads {one_wall / two_wall:.2f}x 1 thread (wall)"
            if "critical_path_ms" in runs[side][two][0]:
                one_cpu = statistics.median(s["critical_path_ms"] for s in runs[side][name])
                two_cpu = statistics.median(s["critical_path_ms"] for s in runs[side][two])
                line += f", {one_cpu / two_cpu:.2f}x by critical path ({one_cpu:.0f} / {two_cpu:.0f} ms)"
            print(line)
PY
