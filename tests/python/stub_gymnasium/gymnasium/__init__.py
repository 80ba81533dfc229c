"""A stand-in for the parts of Gymnasium that erl2d/_gym.py uses (register, make, Env,
spaces.Box), for tests/python/test_gymnasium.py where Gymnasium is not installed."""
import importlib

from . import spaces

_registry = {}


class Env:
    def reset(self, *, seed=None, options=None):
        return None


def register(id, entry_point, **kwargs):  # noqa: A002
    _registry[id] = (entry_point, kwargs)


def make(id, **kwargs):  # noqa: A002
    entry_point, _ = _registry[id]
    module, name = entry_point.split(":")
    return getattr(importlib.import_module(module), name)(**kwargs)
