"""erl2d.Policy: a course run's controller, recomputed and checked, acts with the mean actions a
C++ test pins (tests/data/policy/course_trial0_gen1.txt, written by
tests/picture/test_trained_controller.cpp from the same state), bit for bit; saved and loaded
again it acts the same; sampling follows the caller's stream."""
import os

import numpy as np
import pytest

import erl2d
from conftest import CLI, SOURCE

COURSE = os.path.join(SOURCE, "configs", "course.toml")
PINS = os.path.join(SOURCE, "tests", "data", "policy", "course_trial0_gen1.txt")


def hex_floats(line):
    return np.array([int(h, 16) for h in line.split()[1:]], np.uint32).view(np.float32)


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    out = tmp_path_factory.mktemp("policy") / "course"
    erl2d.run(COURSE, trials="0", threads=2, out=out, stop_after=2)  # generations 0 and 1
    return out


def test_policy_from_a_run_acts_as_the_cpp_learner_pins(course, tmp_path):
    policy = erl2d.Policy.load(course, generation=1)
    assert "generation 1" in policy.source and policy.episodes >= 5  # at least generation 1's 5 episodes
    with open(PINS) as f:
        lines = f.read().splitlines()
    pairs = list(zip(lines[0::2], lines[1::2]))
    assert len(pairs) == 4
    for obs_line, action_line in pairs:
        obs, want = hex_floats(obs_line), hex_floats(action_line)
        got = policy.act(obs)
        assert got.dtype == np.float32 and got.view(np.uint32).tolist() == want.view(np.uint32).tolist()
    # Saved and read back: the same bits, the same actions.
    path = tmp_path / "policy.bin"
    policy.save(path)
    again = erl2d.Policy.load_file(path)
    assert again.learner_hash == policy.learner_hash
    for obs_line, action_line in pairs:
        assert again.act(hex_floats(obs_line)).tobytes() == hex_floats(action_line).tobytes()
    # erl2d export-policy writes the same file.
    exported = tmp_path / "exported.bin"
    assert erl2d.main(["export-policy", str(course), "--generation", "1", "-o", str(exported)]) == 0
    assert exported.read_bytes() == path.read_bytes()


def test_policy_samples_from_the_callers_stream_and_shows_its_weights(course):
    policy = erl2d.Policy.load(course, generation=1)
    obs = hex_floats(open(PINS).readline())
    a = policy.act(obs, deterministic=False, rng=erl2d.ActionStream(5))
    b = policy.act(obs, deterministic=False, rng=erl2d.ActionStream(5))
    c = policy.act(obs, deterministic=False, rng=erl2d.ActionStream(6))
    assert a.tobytes() == b.tobytes() and a.tobytes() != c.tobytes()
    with pytest.raises(erl2d.InputError, match="rng=erl2d.ActionStream"):
        policy.act(obs, deterministic=False)
    with pytest.raises(erl2d.InputError, match="the policy reads"):
        policy.act(obs[:3])
    w = policy.weights
    assert w["actor"][0][0].shape == (64, policy.obs_dim) and w["actor"][-1][0].shape == (policy.act_dim, 64)
    assert w["log_std"].shape == (policy.act_dim,) and w["obs_mean"].shape == (policy.obs_dim,)
    # The mean action by hand from the weights: the normaliser, tanh layers, the mean head.
    x = np.clip((obs.astype(np.float64) - w["obs_mean"]) / np.sqrt(w["obs_var"] + 1e-8), -10, 10).astype(np.float32)
    for i, (W, bias) in enumerate(w["actor"]):
        x = W @ x + bias
        if i < len(w["actor"]) - 1:
            x = np.tanh(x)
    assert np.allclose(x, policy.act(obs), atol=1e-5)


def test_policy_of_a_generation_not_run_is_refused(course):
    with pytest.raises(erl2d.InputError, match=r"no generation 9 \(the trial has generations 0-1\)"):
        erl2d.Policy.load(course, generation=9)


def test_train_keeps_its_learner_as_a_policy(tmp_path):
    body = os.path.join(SOURCE, "morphologies", "antwalker.xml")
    r = erl2d.train(body, episodes=2, seed=1, out=tmp_path / "t")
    policy = erl2d.Policy.load_file(tmp_path / "t" / "policy.bin")
    assert policy.learner_hash == r["final_learner_hash"] and policy.episodes == 2
    assert (tmp_path / "t" / "train.csv").read_text().count("\n") == 3
    # The command writes the same policy file.
    assert erl2d.main(["train", body, "--episodes", "2", "--seed", "1", "--out", str(tmp_path / "c")]) == 0
    assert erl2d.Policy.load_file(tmp_path / "c" / "policy.bin").learner_hash == policy.learner_hash
