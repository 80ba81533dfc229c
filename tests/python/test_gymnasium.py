"""gymnasium.make("erl2d/Walker-v0") when Gymnasium is importable. Debian has no Gymnasium, so
the test also runs against a minimal stand-in (stub_gymnasium/) with the calls erl2d makes."""
import os
import subprocess
import sys

from conftest import BASELINE

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = f"""
import numpy as np, gymnasium, erl2d
env = gymnasium.make("erl2d/Walker-v0", body={BASELINE!r})
obs, info = env.reset(seed=7)
assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
obs, r, term, trunc, info = env.step(np.zeros(env.action_space.shape, np.float32))
print("OK", env.observation_space.shape, env.action_space.shape)
"""


def run_with(path_extra):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([*path_extra, env.get("PYTHONPATH", "")])
    return subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, env=env)


def test_gymnasium_make_with_the_stand_in():
    p = run_with([os.path.join(HERE, "stub_gymnasium")])
    assert p.returncode == 0 and p.stdout.startswith("OK"), p.stderr


def test_gymnasium_make_with_real_gymnasium_when_present():
    import importlib.util
    import pytest
    if importlib.util.find_spec("gymnasium") is None:
        pytest.skip("Gymnasium is not installed (not packaged in Debian)")
    p = run_with([])
    assert p.returncode == 0 and p.stdout.startswith("OK"), p.stderr
