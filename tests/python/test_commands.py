"""simulate, train, python3 -m erl2d and errors: the CLI's numbers and messages."""
import os
import subprocess
import sys

import pytest

import erl2d
from conftest import BASELINE, CLI, SOURCE, cli, cli_error, cli_json


@pytest.mark.parametrize("actions", ["zero", "random", "sine"])
def test_simulate_returns_the_cli_dictionary(actions):
    got = erl2d.simulate(BASELINE, steps=3000, actions=actions, seed=7)
    assert got == cli_json("simulate", BASELINE, "--steps", 3000, "--actions", actions, "--seed", 7, "--json")


def test_simulate_with_a_config_equals_the_cli():
    config = os.path.join(SOURCE, "configs", "smoke.toml")
    got = erl2d.simulate(BASELINE, steps=0, actions="sine", seed=2, config=config)
    assert got == cli_json("simulate", BASELINE, "--actions", "sine", "--seed", 2, "--config", config, "--json")
    assert got["steps"] == 200


def test_train_returns_the_cli_dictionary():
    got = erl2d.train(BASELINE, episodes=2, seed=1)
    assert got == cli_json("train", BASELINE, "--episodes", 2, "--seed", 1, "--json")


def test_python_m_erl2d_is_the_cli():
    args = ["simulate", BASELINE, "--steps", "500", "--actions", "sine", "--seed", "3", "--json"]
    p = subprocess.run([sys.executable, "-m", "erl2d", *args], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout == cli(*args)[1]
    bad = subprocess.run([sys.executable, "-m", "erl2d", "check", "no-such-body.xml"], capture_output=True, text=True)
    c = subprocess.run([CLI, "check", "no-such-body.xml"], capture_output=True, text=True)
    assert (bad.returncode, bad.stderr) == (c.returncode, c.stderr) and c.returncode == 2


def test_missing_body_raises_input_error_with_the_cli_message():
    with pytest.raises(erl2d.InputError) as e:
        erl2d.load_body("no-such-body.xml")
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_error("simulate", "no-such-body.xml")


@pytest.mark.parametrize("name", ["malformed.xml", "bad_number.xml", "duplicate_names.xml", "bad_axis.xml"])
def test_malformed_body_raises_input_error_with_the_cli_message(name):
    path = os.path.join(SOURCE, "tests", "data", "morph", name)
    with pytest.raises(erl2d.InputError) as e:
        erl2d.simulate(path)
    assert str(e.value) == cli_error("simulate", path)
    with pytest.raises(erl2d.InputError):
        erl2d.WalkerEnv(path)


def test_bad_config_raises_input_error_with_the_cli_message(tmp_path):
    config = tmp_path / "bad.toml"
    config.write_text("[env]\nepisode_steps = -3\n")
    with pytest.raises(erl2d.InputError) as e:
        erl2d.simulate(BASELINE, config=config)
    assert str(e.value) == cli_error("simulate", BASELINE, "--config", config)
    with pytest.raises(erl2d.InputError) as e:
        erl2d.run(config, trials="0", out=tmp_path / "run")
    assert str(e.value) == cli_error("run", config, "--trials", "0", "--out", tmp_path / "run2")


def test_bad_arguments_raise_input_error():
    with pytest.raises(erl2d.InputError):
        erl2d.simulate(BASELINE, actions="dance")
    with pytest.raises(erl2d.InputError):
        erl2d.run(os.path.join(SOURCE, "configs", "smoke.toml"), trials="x-y", out="r")
