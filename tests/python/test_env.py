"""WalkerEnv: Gymnasium's API shape, and bit equality with the C++ environment and the CLI."""
import numpy as np
import pytest

import erl2d
from conftest import BASELINE, cli_json


def test_spaces_have_gymnasium_shape():
    env = erl2d.WalkerEnv(BASELINE)
    obs_space, act_space = env.observation_space, env.action_space
    body = erl2d.load_body(BASELINE)
    assert obs_space.shape == (body.obs_dim,) and act_space.shape == (body.act_dim,)
    assert obs_space.dtype == np.float32 and act_space.dtype == np.float32
    assert np.all(act_space.low == -1) and np.all(act_space.high == 1)
    assert np.all(np.isinf(obs_space.low)) and np.all(np.isinf(obs_space.high))
    assert act_space.contains(act_space.sample())


def test_reset_and_step_return_gymnasium_tuples():
    env = erl2d.WalkerEnv(BASELINE)
    obs, info = env.reset(seed=3, options=None)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert isinstance(info, dict)
    obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, np.float32))
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert isinstance(reward, float) and np.float32(reward) == reward  # a float32 value
    assert terminated is False and truncated is False
    assert info["steps"] == 1
    for _ in range(env.episode_steps - 1):
        *_, truncated, info = env.step([0.5] * env.action_space.shape[0])  # any sequence of floats
    assert truncated is True and info["steps"] == env.episode_steps


def test_trajectory_is_bit_equal_to_the_cpp_environment_and_the_cli():
    body = erl2d.load_body(BASELINE)
    actions = erl2d.random_actions(7, 3000, body.act_dim)  # what `simulate --actions random --seed 7` applies
    env = erl2d.WalkerEnv(body)
    obs, _ = env.reset(seed=7)
    observations, rewards = [obs], []
    for a in actions:
        obs, r, _, _, _ = env.step(a)
        observations.append(obs)
        rewards.append(r)
    ref_obs, ref_rewards, ref_hash = erl2d._erl2d._reference_rollout(body, 7, actions)
    assert np.stack(observations).tobytes() == ref_obs.tobytes()
    assert np.array(rewards, np.float32).tobytes() == ref_rewards.tobytes()
    c = cli_json("simulate", BASELINE, "--steps", 3000, "--actions", "random", "--seed", 7, "--json")
    assert env.trajectory_hash == ref_hash == c["hash"]
    assert env.episode_return == c["return"]  # summed in double in step order, as the CLI
    assert np.float32(env.x) == np.float32(c["final_x"])


def test_reset_without_seed_continues_the_seed_episodes():
    env = erl2d.WalkerEnv(BASELINE)
    first, _ = env.reset(seed=11)
    second, _ = env.reset()
    again, _ = env.reset(seed=11)
    assert first.tobytes() == again.tobytes() and first.tobytes() != second.tobytes()


def test_box2d_libm_calls_reach_sleef():
    env = erl2d.WalkerEnv(BASELINE)
    env.reset(seed=1)
    before = erl2d._libm_routed_calls()
    for _ in range(10):
        env.step(env.action_space.sample())
    assert erl2d._libm_routed_calls() > before


@pytest.mark.parametrize("bad,what", [([0.0], "motors"), ([float("nan")] * 8, "finite")])
def test_bad_action_raises_input_error(bad, what):
    env = erl2d.WalkerEnv(BASELINE)
    env.reset(seed=1)
    if env.action_space.shape[0] != 8:
        bad = [float("nan")] * env.action_space.shape[0] if what == "finite" else bad
    with pytest.raises(erl2d.InputError, match=what):
        env.step(bad)


def test_hopper_from_gymnasium_loads_and_steps():
    import os
    from conftest import SOURCE
    hopper = os.path.join(SOURCE, "morphologies", "hopper.xml")
    env = erl2d.WalkerEnv(hopper)
    obs, _ = env.reset(seed=0)
    for _ in range(100):
        obs, *_ = env.step(env.action_space.sample())
    assert np.all(np.isfinite(obs))


def _health_config(path, z_range):
    path.write_text(f"[env]\nterminate_when_unhealthy = true\nhealthy_z_range = {z_range}\n")
    return str(path)


def test_step_is_terminated_where_the_health_rule_fires(tmp_path):
    # The torso can never be 5 m above the ground: the first step is unhealthy and ends the episode.
    env = erl2d.WalkerEnv(BASELINE, config=_health_config(tmp_path / "high.toml", "[5.0, 10.0]"))
    env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, np.float32))
    assert terminated is True and truncated is False
    assert info["healthy"] is False and info["steps"] == 1
    assert obs.shape == env.observation_space.shape
    # After reset() the next episode starts again (Gymnasium's contract), and ends at once again.
    env.reset()
    *_, terminated, _, info = env.step(np.zeros(env.action_space.shape, np.float32))
    assert terminated is True and info["steps"] == 1


def test_step_is_not_terminated_while_healthy(tmp_path):
    env = erl2d.WalkerEnv(BASELINE, config=_health_config(tmp_path / "wide.toml", "[-1.0, 10.0]"))
    env.reset(seed=3)
    for _ in range(20):
        *_, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, np.float32))
        assert terminated is False and truncated is False and info["healthy"] is True
    plain = erl2d.WalkerEnv(BASELINE)
    plain.reset(seed=3)
    *_, terminated, _, info = plain.step(np.zeros(plain.action_space.shape, np.float32))
    assert terminated is False and info["healthy"] is True  # no health rule: always healthy
