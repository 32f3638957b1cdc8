"""Shared set-up of the pytest suite (docs/python.md): the checkout's root, the CLI to compare
with (BTCHECK_BINARY, set by ctest; else a build beside the checkout), and a runner for it."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def btcheck_binary() -> str:
    given = os.environ.get("BTCHECK_BINARY")
    if given:
        return given
    for build in ("build/dev", "build/release"):
        candidate = ROOT / build / "btcheck"
        if candidate.exists():
            return str(candidate)
    pytest.skip("no btcheck binary: set BTCHECK_BINARY")


def run_cli(*args: str, cwd=ROOT) -> subprocess.CompletedProcess:
    """The CLI with `args`, from the checkout's root unless told; stdout and stderr as text."""
    return subprocess.run([btcheck_binary(), *args], cwd=cwd, capture_output=True, text=True,
                          check=False)


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    # Paths in the tests are relative to the checkout, as the CLI's are.
    monkeypatch.chdir(ROOT)
