"""btcheck.dask.score on a LocalCluster of two worker processes: the records are the bytes
`btcheck score --no-time` writes on one machine, in input order, and the summary is the same."""

import pytest

distributed = pytest.importorskip("distributed")

import btcheck  # noqa: E402
import btcheck.dask  # noqa: E402
from conftest import ROOT, run_cli  # noqa: E402

DATASET = "fixtures/score/dataset.jsonl"


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=":0", silence_logs=40)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


@pytest.fixture(scope="module")
def cli_output(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "records.jsonl"
    cli = run_cli("score", DATASET, "--no-time", "-o", str(out), "--summary", "json",
                  "--group-by", "meta.method")
    assert cli.returncode in (0, 1), cli.stderr
    return out.read_text(), cli.stdout


@pytest.mark.parametrize("partition_rows", [1, 5, 100])
def test_records_byte_identical(client, cli_output, partition_rows, tmp_path):
    records, summary = cli_output
    out = tmp_path / "dask.jsonl"
    seen = []
    result = btcheck.dask.score(DATASET, client, partition_rows=partition_rows, output=out,
                                progress=lambda d, t: seen.append((d, t)))
    assert result.to_jsonl() == records
    assert out.read_text() == records
    assert result.summary("json", group_by=["meta.method"]) == summary
    assert seen[-1] == (11, 11)


def test_workers_keep_their_scorers(client):
    btcheck.dask.score(DATASET, client, partition_rows=2, progress=False)
    counts = client.run(btcheck.dask.worker_scorers)
    assert len(counts) == 2
    assert all(n == 1 for n in counts.values())


def test_duplicate_ids_across_partitions(client, tmp_path):
    lines = (ROOT / DATASET).read_text().splitlines()
    dataset = tmp_path / "dup.jsonl"
    text = "\n".join(lines + [lines[0]]) + "\n"
    text = text.replace("../sim/", str(ROOT / "fixtures/sim") + "/").replace(
        '"code": "enter.py"', '"code": "' + str(ROOT / "fixtures/score/enter.py") + '"')
    dataset.write_text(text)
    out = tmp_path / "cli.jsonl"
    cli = run_cli("score", str(dataset), "--no-time", "-o", str(out), "--summary", "none")
    assert cli.returncode in (0, 1), cli.stderr
    result = btcheck.dask.score(dataset, client, partition_rows=4, progress=False)
    assert result.to_jsonl() == out.read_text()
    assert result.records[-1].verdict == "error"
    assert "duplicate id" in result.records[-1].error


def test_manifest_refused(client):
    with pytest.raises(btcheck.InputError) as caught:
        btcheck.dask.score("fixtures/sim/manifest.json", client, progress=False)
    assert "JSONL" in caught.value.message
