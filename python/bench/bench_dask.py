"""Throughput of btcheck.dask.score on a LocalCluster of 1, 2 and 4 worker processes (one thread
each) against `btcheck score` on one machine, on one dataset (docs/scale-out.md).

    /usr/bin/python3 python/bench/make_dataset.py --rows 100000 -o /tmp/household-100k.jsonl
    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_dask.py \
        /tmp/household-100k.jsonl --binary build/release/btcheck --workers 1 2 4

Every run's records are checked against the CLI's, byte for byte.
"""

import argparse
import subprocess
import tempfile
import time

import distributed

import btcheck.dask


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dataset")
    parser.add_argument("--binary", default="build/release/btcheck")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2, 4])
    parser.add_argument("--partition-rows", type=int, default=2000)
    parser.add_argument("--no-reference", action="store_true",
                        help="skip the one-machine run (and so the byte comparison)")
    args = parser.parse_args()
    expected = None if args.no_reference else reference(args)
    for workers in args.workers:
        cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1,
                                           processes=True, dashboard_address=":0",
                                           silence_logs=40)
        with distributed.Client(cluster) as client:
            start = time.perf_counter()
            result = btcheck.dask.score(args.dataset, client,
                                        partition_rows=args.partition_rows, progress=False)
            seconds = time.perf_counter() - start
        cluster.close()
        same = "not checked" if expected is None else result.to_jsonl() == expected
        print(f"{workers} worker(s): {len(result)} rows, {seconds:.1f} s, "
              f"{len(result) / seconds:.0f} rows/s, records identical: {same}", flush=True)


def reference(args):
    with tempfile.NamedTemporaryFile(suffix=".jsonl") as out:
        start = time.perf_counter()
        subprocess.run([args.binary, "score", args.dataset, "--no-time", "-q", "-o", out.name,
                        "--summary", "none"], check=False)
        seconds = time.perf_counter() - start
        with open(out.name, encoding="utf-8") as f:
            expected = f.read()
    rows = expected.count("\n")
    print(f"{rows} rows; btcheck score -j0 (one process, all cores): {seconds:.1f} s, "
          f"{rows / seconds:.0f} rows/s", flush=True)
    return expected


if __name__ == "__main__":
    main()
