"""The Python suite (run by ctest as python_pytest, so by tools/run-tests): PYTHONPATH holds the
build's python/ folder; ERL2D_CLI is the erl2d executable of the same build, ERL2D_SOURCE_DIR the
checkout. Run by hand:
    PYTHONPATH=build/python ERL2D_CLI=build/src/cli/erl2d ERL2D_SOURCE_DIR=$PWD python3 -m pytest tests/python
"""
import json
import os
import subprocess

import pytest

SOURCE = os.environ.get("ERL2D_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.environ.get("ERL2D_CLI", os.path.join(SOURCE, "build", "src", "cli", "erl2d"))
BASELINE = os.path.join(SOURCE, "morphologies", "antwalker.xml")


def cli(*args, check=True):
    """Runs the build's erl2d; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"erl2d {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def cli_error(*args):
    """The message the CLI prints for bad input, without its 'erl2d: error: ' prefix."""
    code, _, err = cli(*args, check=False)
    assert code == 2, f"erl2d {' '.join(map(str, args))}: exit {code}, expected 2: {err}"
    line = err.strip().splitlines()[-1]
    assert line.startswith("erl2d: error: "), err
    return line[len("erl2d: error: "):]


@pytest.fixture
def baseline():
    return BASELINE


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    """Every test in its own folder: nothing may depend on the checkout being the current folder."""
    monkeypatch.chdir(tmp_path)
