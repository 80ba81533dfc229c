"""erl2d.VectorWalkerEnv: n envs stepped in C++ threads, each env's bits those of a single
WalkerEnv with the same seed and actions, through Gymnasium 1.0's next-step autoreset."""
import os

import numpy as np
import pytest

import erl2d
from conftest import SOURCE

SMOKE = os.path.join(SOURCE, "configs", "smoke.toml")  # 200-step episodes
BASELINE = os.path.join(SOURCE, "morphologies", "antwalker.xml")


def test_eight_vector_envs_equal_eight_single_envs_over_two_episodes():
    n, steps = 8, 450  # 200-step episodes: two end, the third begins (autoreset runs twice)
    body = erl2d.load_body(BASELINE, SMOKE)
    vec = erl2d.VectorWalkerEnv(body, n, threads=4)
    singles = [erl2d.WalkerEnv(body) for _ in range(n)]
    rng = np.random.default_rng(1)
    obs, _ = vec.reset(seed=40)  # env i: seed 40 + i
    for i, e in enumerate(singles):
        o, _ = e.reset(seed=40 + i)
        assert np.array_equal(obs[i], o)
    ends = [0] * n
    pending_reset = [False] * n
    for t in range(steps):
        actions = rng.uniform(-1, 1, (n, body.act_dim)).astype(np.float32)
        hashes_before = vec.trajectory_hashes
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        assert obs.shape == (n, body.obs_dim) and rewards.dtype == np.float32
        for i, e in enumerate(singles):
            if pending_reset[i]:  # next-step autoreset: this call reset env i, its action ignored
                o, _ = e.reset()
                assert rewards[i] == 0 and not terminated[i] and not truncated[i]
                pending_reset[i] = False
            else:
                o, r, te, tr, _ = e.step(actions[i])
                assert np.float32(r) == rewards[i] and te == terminated[i] and tr == truncated[i]
                if te or tr:
                    assert hashes_before[i] != e.trajectory_hash
                    assert vec.trajectory_hashes[i] == e.trajectory_hash, f"env {i}, episode {ends[i]}"
                    ends[i] += 1
                    pending_reset[i] = True
            assert np.array_equal(obs[i], o), f"env {i}, step {t}"
    assert ends == [2] * n
    assert vec.trajectory_hashes == [e.trajectory_hash for e in singles]


def test_vector_env_of_several_bodies_and_a_seed_list():
    bodies = [BASELINE, BASELINE, os.path.join(SOURCE, "morphologies", "antwalker.xml")]
    vec = erl2d.VectorWalkerEnv(bodies, config=SMOKE)
    assert vec.num_envs == 3 and vec.observation_space.shape[0] == 3
    obs, _ = vec.reset(seed=[5, 6, 5])
    assert np.array_equal(obs[0], obs[2]) and not np.array_equal(obs[0], obs[1])
    with pytest.raises(erl2d.InputError, match="2 seeds for 3 envs"):
        vec.reset(seed=[1, 2])
    with pytest.raises(erl2d.InputError, match="actions must be 3 x"):
        vec.step(np.zeros((2, 8), np.float32))
