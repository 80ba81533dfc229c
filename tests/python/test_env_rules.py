"""erl2d.WalkerEnv against the rules Gymnasium's and Stable-Baselines3's env checkers apply
(gymnasium.utils.env_checker.check_env of Gymnasium 1.0, stable_baselines3.common.env_checker.
check_env of Stable-Baselines3 2.3), written out here because neither is packaged in Debian 12;
run with erl2d's own Box and, in a child process, with Gymnasium's stand-in (stub_gymnasium/)."""
import os
import subprocess
import sys

import numpy as np

import erl2d
from conftest import SOURCE

HERE = os.path.dirname(os.path.abspath(__file__))
SMOKE = os.path.join(SOURCE, "configs", "smoke.toml")


def check_rules(env):
    """The checks, in the order the two checkers make them; an AssertionError names the rule."""
    obs_space, act_space = env.observation_space, env.action_space
    # Spaces: Box, float32, 1-D, matching shapes; SB3 wants a symmetric, normalised action space.
    for name, space in (("observation", obs_space), ("action", act_space)):
        assert type(space).__name__ == "Box", f"{name} space is a {type(space).__name__}"
        assert space.dtype == np.float32 and len(space.shape) == 1, f"{name} space: float32 and 1-D"
    assert np.all(act_space.low == -1) and np.all(act_space.high == 1), "SB3: actions normalised to [-1, 1]"
    # reset(seed=, options=) -> (obs, dict); obs in the space, of its dtype.
    obs, info = env.reset(seed=3)
    assert isinstance(info, dict), "reset returns (obs, info: dict)"
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == obs_space.shape
    assert obs_space.contains(obs), "reset's observation is in the observation space"
    # Determinism of reset: the same seed gives the same observation (Gymnasium's check_reset_seed),
    # and options are accepted.
    again, _ = env.reset(seed=3, options={})
    assert np.array_equal(obs, again), "reset(seed=s) twice gives the same observation"
    other, _ = env.reset(seed=4)
    assert not np.array_equal(obs, other), "another seed gives another reset"
    env.reset(seed=3)
    # step -> (obs, float reward, bool terminated, bool truncated, dict).
    out = env.step(act_space.sample())
    assert isinstance(out, tuple) and len(out) == 5, "step returns 5 values"
    obs, reward, terminated, truncated, info = out
    assert obs_space.contains(obs), "step's observation is in the observation space"
    assert isinstance(reward, float) and np.isfinite(reward), "reward is a finite float"
    assert isinstance(terminated, bool) and isinstance(truncated, bool), "terminated and truncated are bool"
    assert isinstance(info, dict), "info is a dict"
    # Render modes declared in metadata, render_fps with them (Gymnasium's check_env warns otherwise).
    assert "render_modes" in env.metadata and "render_fps" in env.metadata
    assert env.render_mode is None or env.render_mode in env.metadata["render_modes"]
    # An episode ends by truncation at episode_steps without the health rule.
    steps = 1
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(np.zeros(act_space.shape, np.float32))
        steps += 1
    assert truncated and steps == env.episode_steps, "truncated on the episode's last step"
    env.close()


def test_walker_env_follows_the_checkers_rules_with_its_own_box():
    check_rules(erl2d.WalkerEnv(config=SMOKE) if False else erl2d.WalkerEnv(erl2d.load_body(
        os.path.join(SOURCE, "morphologies", "antwalker.xml"), SMOKE)))


def test_walker_env_follows_the_checkers_rules_with_gymnasiums_box():
    code = f"""
import sys; sys.path.insert(0, {HERE!r})
import erl2d, gymnasium
from test_env_rules import check_rules
env = gymnasium.make("erl2d/Walker-v0")  # the baseline body by default
assert env.walker.body.path.endswith("antwalker.xml")
check_rules(erl2d.WalkerEnv(erl2d.load_body({os.path.join(SOURCE, 'morphologies', 'antwalker.xml')!r}, {SMOKE!r})))
print("OK")
"""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([os.path.join(HERE, "stub_gymnasium"), env.get("PYTHONPATH", "")])
    env.pop("ERL2D_SOURCE_DIR", None)  # the default body comes from the build's own checkout
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert p.returncode == 0 and p.stdout.strip().endswith("OK"), p.stderr


def test_rgb_array_frames_follow_the_episode():
    env = erl2d.WalkerEnv(render_mode="rgb_array")
    assert erl2d.WalkerEnv().render() is None
    env.reset(seed=7)
    first = env.render()
    assert first.dtype == np.uint8 and first.ndim == 3 and first.shape[2] == 3
    assert first.shape[1] >= 640 and first.shape[0] >= 200
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 8, "a frame with a body in it, not blank"
    for _ in range(60):
        env.step(env.action_space.sample())
    later = env.render()
    assert later.shape == first.shape, "every frame of an episode has one size (RecordVideo needs it)"
    assert not np.array_equal(first, later)
    assert env.metadata["render_fps"] == 60
