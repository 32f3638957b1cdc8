"""Writes a large JSONL dataset by repeating the household benchmark's rows
(domains/household/benchmark.json) with fresh ids and absolute paths, for measuring
btcheck.dask.score (docs/scale-out.md).

    /usr/bin/python3 python/bench/make_dataset.py --rows 100000 -o /tmp/household-100k.jsonl
"""

import argparse
import json
import os

FILE_KEYS = ("tree", "code", "response", "session", "domain", "task")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=100_000)
    parser.add_argument("-o", "--output", required=True)
    args = parser.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    base = os.path.join(root, "domains", "household")
    with open(os.path.join(base, "benchmark.json"), encoding="utf-8") as f:
        rows = json.load(f)
    with open(args.output, "w", encoding="utf-8") as out:
        for i in range(args.rows):
            row = dict(rows[i % len(rows)])
            row["id"] = f"{row['id']}#{i // len(rows)}"
            for key in FILE_KEYS:
                if key in row:
                    row[key] = os.path.join(base, row[key])
            out.write(json.dumps(row, ensure_ascii=False, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main()
