"""erl2d.WalkerEnv as a gymnasium.Env, registered as erl2d/Walker-v0 when Gymnasium is importable
(it is not packaged in Debian; erl2d never needs it)."""
import gymnasium
import numpy as np

from . import WalkerEnv


class GymWalkerEnv(gymnasium.Env):
    """gymnasium.make("erl2d/Walker-v0", body=None, config=None, render_mode=None): body None is the
    baseline (morphologies/antwalker.xml); render_mode "rgb_array" gives frames (RecordVideo)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}

    def __init__(self, body=None, config=None, render_mode=None):
        self._walker = WalkerEnv(body, config, render_mode)
        self.metadata = self._walker.metadata
        self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, self._walker.observation_space.shape, np.float32)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, self._walker.action_space.shape, np.float32)
        self.render_mode = render_mode

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self._walker.reset(seed=seed, options=options)

    def step(self, action):
        return self._walker.step(action)

    def render(self):
        return self._walker.render()

    @property
    def walker(self):
        return self._walker


gymnasium.register(id="erl2d/Walker-v0", entry_point="erl2d._gym:GymWalkerEnv")
