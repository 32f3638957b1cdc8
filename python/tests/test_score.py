"""btcheck.score against `btcheck score`: the same record bytes and summaries; progress is
reported through the callback and changes no output."""

import json

import btcheck
from conftest import run_cli

DATASET = "fixtures/score/dataset.jsonl"


def cli_records(tmp_path, dataset=DATASET, *extra):
    out = tmp_path / "records.jsonl"
    cli = run_cli("score", dataset, "--no-time", "-o", str(out), "--summary", "json", *extra)
    assert cli.returncode in (0, 1), cli.stderr
    return out.read_text(), cli.stdout


def test_records_and_summary_equal_the_cli(tmp_path):
    records, summary = cli_records(tmp_path)
    result = btcheck.score(DATASET, time=False, jobs=2, progress=False)
    assert result.to_jsonl() == records
    assert result.summary("json") == summary
    assert len(result.records) == 11
    assert result.records[0].id == "xml-good"


def test_group_by_summary_equals_the_cli(tmp_path):
    _, summary = cli_records(tmp_path, DATASET, "--group-by", "meta.model")
    result = btcheck.score(DATASET, time=False, progress=False)
    assert result.summary("json", group_by=["meta.model"]) == summary
    groups = result.summary_dict(group_by=["meta.model"])
    assert groups == json.loads(summary)


def test_progress_callback_counts_every_row_and_changes_nothing(tmp_path):
    records, _ = cli_records(tmp_path)
    seen = []
    result = btcheck.score(DATASET, time=False, jobs=2, progress=lambda d, t: seen.append((d, t)))
    assert result.to_jsonl() == records
    assert seen[-1] == (11, 11)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)
    assert all(t == 11 for _, t in seen)


def test_time_is_in_records_unless_left_out():
    with_time = btcheck.score(DATASET, jobs=1, progress=False)
    assert all("time_ms" in r for r in with_time.records)
    assert all("time_ms" not in r for r in btcheck.score(DATASET, time=False,
                                                         progress=False).records)


def test_scorer_reused_across_batches(tmp_path):
    records, _ = cli_records(tmp_path)
    scorer = btcheck.Scorer()
    first = scorer.score(DATASET, time=False, progress=False)
    second = scorer.score(DATASET, time=False, progress=False)
    assert first.to_jsonl() == second.to_jsonl() == records


def test_progress_error_is_raised_after_scoring():
    def broken(done, total):
        raise RuntimeError("stop")

    try:
        btcheck.score(DATASET, time=False, progress=broken)
    except RuntimeError as error:
        assert str(error) == "stop"
    else:
        raise AssertionError("the callback's error was lost")


def test_unreadable_dataset_is_input_error(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text("not json\n")
    try:
        btcheck.score(bad, progress=False)
    except btcheck.InputError as error:
        assert error.file == str(bad)
        assert error.line == 1
    else:
        raise AssertionError("expected InputError")


def test_cli_progress_bar_only_on_a_terminal(tmp_path):
    """Without a terminal, `btcheck score` writes nothing to stderr: no bar in machine output."""
    out = tmp_path / "records.jsonl"
    cli = run_cli("score", DATASET, "--no-time", "-o", str(out), "--summary", "none")
    assert cli.stderr == ""
    assert cli.stdout == ""


def test_cli_progress_bar_on_a_terminal_leaves_stdout_alone(tmp_path):
    """With stderr a terminal, `btcheck score` draws its bar there; stdout's summary is the
    same bytes as without one."""
    import os
    import subprocess

    from conftest import btcheck_binary

    args = [btcheck_binary(), "score", DATASET, "--no-time", "-o", str(tmp_path / "r.jsonl")]
    plain = subprocess.run(args, capture_output=True, text=True, check=False)
    main, side = os.openpty()
    try:
        shown = subprocess.run(args, stdout=subprocess.PIPE, stderr=side, text=True,
                               check=False)
        os.close(side)
        side = -1
        drawn = b""
        while True:
            try:
                chunk = os.read(main, 65536)
            except OSError:
                break
            if not chunk:
                break
            drawn += chunk
    finally:
        if side != -1:
            os.close(side)
        os.close(main)
    assert shown.returncode == plain.returncode
    assert shown.stdout == plain.stdout
    assert b"11/11 rows" in drawn
    assert plain.stderr == ""
