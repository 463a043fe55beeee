"""sumodrive.make(): one DrivingEnv (one SUMO in this process) as a gymnasium.Env."""

import gymnasium
import numpy as np
from gymnasium import spaces

from sumodrive import _core
from sumodrive.config import overrides_yaml, resolve_config


def observation_space(channels, height, width, measurements, camera_shape=(0, 0, 0)):
    """The Dict space: bev (C, H, W) uint8, measurements (M,) float32, cameras (N, H, W, 3) uint8."""
    d = {
        "bev": spaces.Box(0, 255, (channels, height, width), np.uint8),
        "measurements": spaces.Box(-np.inf, np.inf, (measurements,), np.float32),
    }
    if camera_shape[0] > 0:
        d["cameras"] = spaces.Box(0, 255, tuple(camera_shape) + (3,), np.uint8)
    return spaces.Dict(d)


ACTION_SPACE = spaces.Box(-1.0, 1.0, (2,), np.float32)  # (acc, steer) as ROACH: acc >= 0 throttle


class SumodriveEnv(gymnasium.Env):
    """One ego car in a SUMO town (see sumodrive.make).

    Observations are numpy views of the env's own buffers, valid until the next step/reset;
    with ``copy=True`` they are copies. ``info`` holds the step's ``events`` (type, t in s,
    x/y in m in the map frame, actor uid), ``route_completion``, ``affected_by_red_light``,
    ``end`` and ``reward_terms``; at the episode's end also ``driving_score``,
    ``infraction_score`` and ``infractions`` (the leaderboard's formula).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, config="demo", render_mode=None, copy=False, termination="training", **overrides):
        if render_mode not in (None, "rgb_array"):
            raise _core.ConfigError(f"make(): render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self._core = _core.Env(resolve_config(config), overrides_yaml(overrides), termination)
        self.render_mode = render_mode
        self.copy = copy
        self.route_ids = list(self._core.route_ids())
        self.dt = self._core.dt  # s per step
        self.metadata = dict(self.metadata, render_fps=round(1.0 / self._core.dt))
        c = self._core
        self.observation_space = observation_space(
            c.channels, c.height, c.width, c.num_measurements, c.camera_shape
        )
        self.action_space = ACTION_SPACE
        self._episodes = 0

    def _obs(self):
        c = self._core
        obs = {"bev": c.bev_view(), "measurements": c.measurements_view()}
        if "cameras" in self.observation_space.spaces:
            obs["cameras"] = c.cameras_view()
        return {k: v.copy() for k, v in obs.items()} if self.copy else obs

    def _route(self, options):
        route = options.get("route")
        if route is None:  # drawn from the env's generator: the same seed gives the same route
            return int(self.np_random.integers(len(self.route_ids)))
        if isinstance(route, str):
            return self._core.route_index(route)
        return int(route)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = dict(options or {})
        episode_seed = seed if seed is not None else int(self.np_random.integers(0, 2**31 - 1))
        offset = float(options.get("start_offset", -1.0))
        route = self._route(options)
        self._core.reset(int(episode_seed), route, offset)
        self._episodes += 1
        return self._obs(), {"route": self.route_ids[route], "seed": episode_seed}

    def step(self, action):
        reward, terminated, truncated, info = self._core.step(np.asarray(action))
        return self._obs(), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        """The colour BEV (H, W, 3) RGB, with the cameras' images beside it when they are on."""
        if self.render_mode != "rgb_array":
            return None
        bev = self._core.color_bev(1)
        if "cameras" not in self.observation_space.spaces:
            return bev
        cams = self._core.cameras_view()
        strip = np.concatenate(list(cams), axis=1)  # cameras side by side
        rows = np.linspace(0, strip.shape[0] - 1, bev.shape[0]).astype(int)
        cols = np.linspace(0, strip.shape[1] - 1, int(strip.shape[1] * bev.shape[0] / strip.shape[0])).astype(int)
        return np.concatenate([bev, strip[rows][:, cols]], axis=1)

    def expert_action(self):
        """The autopilot's (acc, steer) in [-1, 1] for the current state (imitation, DAgger)."""
        return np.asarray(self._core.expert_action(), dtype=np.float32)

    def score(self):
        """The episode's DS, RC, IS and infraction counts so far."""
        return self._core.score()

    @property
    def ego_speed(self):
        """The ego's speed, m/s."""
        return self._core.ego_speed()

    def close(self):
        """Drops the env (its SUMO ends once no observation view refers to it any more)."""
        self._core = None
        super().close()


def make(config="demo", **kwargs):
    """A gymnasium.Env on an experiment config (a path or a shipped config's name).

    Keyword arguments: ``render_mode`` (None or "rgb_array"), ``copy`` (observations as copies),
    ``termination`` ("training" as ROACH trains, or "leaderboard" as ``sumodrive batch``
    scores); any other is a config override, e.g. ``traffic={"vehicles": 10}`` or
    ``traffic__vehicles=10``. A bad key or value raises sumodrive.ConfigError with the C++
    reader's message.
    """
    return SumodriveEnv(config, **kwargs)
