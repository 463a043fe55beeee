"""sumodrive.load_policy(): a PPO checkpoint as a callable on observations."""

import json

import numpy as np

from sumodrive import _core


class Policy:
    """A trained ROACH policy: ``policy(obs)`` -> (acc, steer) float32, its deterministic action.

    ``obs`` is an observation dict (``bev``, ``measurements``) of one env, shapes (C, H, W) and
    (M,), or of a vector env, (N, C, H, W) and (N, M), giving (N, 2).
    ``observation`` holds the settings it was trained with (sources, BEV geometry): make the env
    with them, e.g. ``sumodrive.make(cfg, observation={"stop_zone": "gt_binary"})``.
    """

    def __init__(self, checkpoint):
        self._core = _core.Policy(str(checkpoint))
        self.meta = json.loads(self._core.meta_json)
        self.observation = self.meta.get("observation", {})

    def __call__(self, obs):
        return self._core(np.asarray(obs["bev"]), np.asarray(obs["measurements"]))


def load_policy(checkpoint):
    """Loads a PPO checkpoint (e.g. experiments/models/agent_ppo.pt); sumodrive.ConfigError if missing or bad."""
    return Policy(checkpoint)
