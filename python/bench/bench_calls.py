"""Per-call cost of btcheck in-process (the Python module) against the CLI as a process, in one
run, on the same trees (docs/python.md, "Cost of a call").

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_calls.py \
        --binary build/release/btcheck [--calls 200]

Each case is timed call by call; the medians are printed. "in-process" reuses one Task (the
loop's case); "in-process, reloading" loads the domain and task in every call; "CLI" starts
`btcheck simulate ... --format json` as a process and reads its output.
"""

import argparse
import os
import statistics
import subprocess
import sys
import time

import btcheck

CASES = [
    ("kitchen XML", "fixtures/sim/kitchen/good.xml", "fixtures/sim/kitchen/domain.pddl",
     "fixtures/sim/kitchen/task.pddl", ["(door-open)"]),
    ("door Code-BT", "fixtures/score/enter.py", "fixtures/sim/door/domain.json",
     "fixtures/sim/door/task.json", []),
]


def timed(call, calls):
    samples = []
    for _ in range(calls):
        start = time.perf_counter()
        call()
        samples.append((time.perf_counter() - start) * 1000)
    return statistics.median(samples)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default="build/release/btcheck")
    parser.add_argument("--calls", type=int, default=200)
    args = parser.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    os.chdir(root)
    print(f"median ms per call over {args.calls} calls (python {sys.version.split()[0]}, "
          f"{sys.executable})")
    print(f"{'case':<16} {'in-process':>11} {'reloading':>10} {'CLI':>8} {'CLI/in-process':>15}")
    for name, tree, domain, task, vary in CASES:
        loaded = btcheck.load_task(domain, task)
        expected = btcheck.simulate(tree, task=loaded, vary=vary).to_json()
        cli_args = [args.binary, "simulate", tree, "--domain", domain, "--task", task,
                    "--format", "json"]
        for atom in vary:
            cli_args += ["--vary", atom]
        cli = subprocess.run(cli_args, capture_output=True, text=True, check=False)
        assert cli.stdout == expected, "the CLI and the module disagree"
        warm = timed(lambda: btcheck.simulate(tree, task=loaded, vary=vary).to_json(),
                     args.calls)
        cold = timed(lambda: btcheck.simulate(tree, domain, task, vary=vary).to_json(),
                     args.calls)
        process = timed(lambda: subprocess.run(cli_args, capture_output=True, check=False),
                        args.calls)
        print(f"{name:<16} {warm:>11.3f} {cold:>10.3f} {process:>8.2f} {process / warm:>14.0f}x")


if __name__ == "__main__":
    main()
