"""simulate(...).to_dict() is the CLI's JSON, for every case of the simulator's manifest
(fixtures/sim/manifest.json): the same bytes, and so the same objects."""

import json

import pytest

import btcheck
from conftest import ROOT, run_cli

SIM = "fixtures/sim"
CASES = json.loads((ROOT / SIM / "manifest.json").read_text())


def test_manifest_has_cases():
    assert len(CASES) >= 44  # the manifest as it was when this test was written, or more


@pytest.mark.parametrize("case", CASES, ids=[f"{i}-{c['name']}" for i, c in enumerate(CASES)])
def test_to_dict_equals_cli_json(case):
    tree, domain, task = (f"{SIM}/{case[key]}" for key in ("tree", "domain", "task"))
    args = ["simulate", tree, "--domain", domain, "--task", task, "--format", "json"]
    for atom in case["vary"]:
        args += ["--vary", atom]
    for group in case["oneof"]:
        args += ["--oneof", group]
    options = {}
    if "max_ticks" in case:
        args += ["--max-ticks", str(case["max_ticks"])]
        options["max_ticks"] = case["max_ticks"]
    cli = run_cli(*args)
    assert cli.returncode in (0, 1), cli.stderr
    result = btcheck.simulate(tree, domain, task, vary=case["vary"], oneof=case["oneof"],
                              **options)
    assert result.to_json() == cli.stdout
    assert result.to_dict() == json.loads(cli.stdout)
    assert result.verdict == case["expected"]["verdict"]
    assert (cli.returncode == 0) == (result.verdict == "good")
