"""Scoring a dataset on a Dask cluster (docs/scale-out.md).

``score(dataset, client)`` reads and checks the dataset once on the client (ids, the input
hash of each row), cuts it into partitions of ``partition_rows`` rows and scores each on a
worker. A worker keeps one scorer per set of options for as long as it lives, so a domain and a
task are loaded once per worker, not once per partition. What moves over the network is the
rows (their JSONL lines) and the records; the files rows name (trees, domains, tasks) are read
by the workers at the same paths, so they must see the same files (a shared file system, or the
same checkout on every machine). The records come back in input order, byte for byte what
``btcheck score --no-time`` writes on one machine, and the summary is computed over all of
them, as the command computes it.
"""

from __future__ import annotations

import os
import threading
from typing import Any, Dict, Optional, Tuple, Union

from . import Progress, ScoreResult, _btcheck, progress_callback, score_options

__all__ = ["score", "worker_scorers"]

_SCORERS: Dict[Tuple, "_btcheck.Scorer"] = {}
_SCORERS_LOCK = threading.Lock()


def worker_scorers() -> int:
    """How many scorers (each with its domain cache) this process keeps: one per option set."""
    return len(_SCORERS)


def _scorer(options: "_btcheck.ScoreOptions") -> "_btcheck.Scorer":
    key = (options.max_ticks, options.max_states, options.memo_bytes, options.lint_trees,
           options.single_initial_state)
    with _SCORERS_LOCK:
        scorer = _SCORERS.get(key)
        if scorer is None:
            scorer = _SCORERS[key] = _btcheck.Scorer(options)
        return scorer


def _score_partition(file: str, rows: list, options: "_btcheck.ScoreOptions", jobs: int,
                     with_time: bool) -> list:
    """On a worker: the records of one partition, as JSON lines."""
    return _scorer(options).score_planned(file, rows, jobs, with_time)


def score(dataset: Union[str, "os.PathLike[str]"], client: Any, *, partition_rows: int = 1000,
          jobs: int = 1, time: bool = False, progress: Progress = "auto",
          output: Optional[Union[str, "os.PathLike[str]"]] = None, max_ticks: int = 10000,
          max_states: int = 1 << 32, memo_mb: int = 256, lint: bool = True,
          single_initial_state: bool = False) -> ScoreResult:
    """Scores a JSONL dataset on the workers of a ``distributed.Client``.

    ``jobs``: rows scored in parallel inside one worker task (1 suits a worker per core, as a
    LocalCluster of processes gives). ``time=False`` leaves time_ms out, as ``--no-time`` does,
    so that the records are the same bytes however the rows were spread. ``output``: also
    write the records there (atomically). ``progress``: a callable ``(rows_done, total)``, True
    for tqdm, or "auto" (tqdm on a terminal). Returns the records in input order.
    """
    from distributed import as_completed

    if partition_rows < 1:
        raise ValueError("partition_rows must be at least 1")
    path = os.fspath(dataset)
    options = score_options(max_ticks, max_states, memo_mb, lint, single_initial_state)
    planned = _btcheck.plan_dataset(path, options)
    parts = [planned[i:i + partition_rows] for i in range(0, len(planned), partition_rows)]
    futures = {}
    run = f"btcheck-score-{os.getpid()}-{id(parts)}"
    for index, part in enumerate(parts):
        # The rows go straight to a worker (scatter), not through the scheduler inside the task.
        [rows] = client.scatter([part], hash=False)
        future = client.submit(_score_partition, path, rows, options, jobs, time,
                               key=f"{run}-{index}", pure=False)
        futures[future] = index
    report = progress_callback(progress)
    results: list = [None] * len(parts)
    done = 0
    for future in as_completed(list(futures)):
        index = futures[future]
        results[index] = future.result()
        done += len(parts[index])
        if report is not None:
            report(done, len(planned))
    lines = [line for part in results for line in part]
    result = ScoreResult(lines)
    if output is not None:
        _write_atomically(os.fspath(output), result.to_jsonl())
    return result


def _write_atomically(path: str, text: str) -> None:
    partial = path + ".partial"
    with open(partial, "w", encoding="utf-8", newline="\n") as out:
        out.write(text)
        out.flush()
        os.fsync(out.fileno())
    os.replace(partial, path)

