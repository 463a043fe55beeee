"""sumodrive.make_vec(): env worker processes (one SUMO each) as a gymnasium.vector.VectorEnv."""

import os

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from sumodrive import _core
from sumodrive.config import overrides_yaml, resolve_config
from sumodrive.env import ACTION_SPACE, observation_space

WORKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "env_worker")


class SumodriveVectorEnv(VectorEnv):
    """``num_envs`` DrivingEnvs in worker processes, stepped in lock-step (see make_vec).

    ``bev`` (N, C, H, W), ``measurements`` (N, M) and, when the config turns cameras on,
    ``cameras`` (N, K, H, W, 3) are strided numpy views of the workers' shared-memory slots (no
    copy), valid until the next step/reset (``copy=True``: copies). The step's results are read
    through views of the same slots, made once.
    ``info`` (Gymnasium's vector convention: per key an array over the envs and a ``_key`` mask):
    ``events`` (per env the list of this step's events, as make's), ``route_completion``,
    ``affected_by_red_light``, ``end``, ``tick``, ``seed``, ``route``; for the envs whose episode
    ended this step ``driving_score`` and ``infraction_score`` (masked by the end).
    Autoreset: ``metadata["autoreset_mode"]``, next-step (Gymnasium 1.x's default: an env
    that ended starts its next episode in the next step, its action ignored; its worker resets
    while the others step) or same-step (the final observation and info then in
    ``info["final_obs"]`` and ``info["final_info"]``). A worker that crashes is restarted: its episode is reported
    truncated with ``info["worker_restarted"]`` and the reason in ``info["restart_reason"]``, and
    it starts a new episode.
    Episode k of env i has a seed and a route drawn from env i's generator, seeded by reset.
    """

    def __init__(self, config="demo", num_envs=4, copy=False, termination="training",
                 autoreset_mode=AutoresetMode.NEXT_STEP, expert=False, timeout=120.0, **overrides):
        mode = AutoresetMode(autoreset_mode)
        if mode not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise _core.ConfigError(f"make_vec(): autoreset_mode: expected NextStep or SameStep, got {mode.value}")
        self._core = _core.VecEnv(WORKER, resolve_config(config), overrides_yaml(overrides), termination,
                                  int(num_envs), float(timeout))
        self._expert = bool(expert)
        self._core.request_expert_actions(self._expert)
        c = self._core
        self.num_envs = c.num_envs
        self.copy = copy
        self.route_ids = list(c.route_ids)
        self.dt = c.dt  # s per step
        self.metadata = {"autoreset_mode": mode, "render_modes": [], "render_fps": round(1.0 / c.dt)}
        self.single_observation_space = observation_space(c.channels, c.height, c.width, c.num_measurements,
                                                          tuple(c.camera_shape))
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.single_action_space = ACTION_SPACE
        self.action_space = batch_space(ACTION_SPACE, self.num_envs)
        self._views = {"bev": c.bev_view(), "measurements": c.measurements_view()}
        if "cameras" in self.single_observation_space.spaces:
            self._views["cameras"] = c.cameras_view()
        self._r = c.result_views()  # the slots' result fields, (N,) views
        self._end_names = np.array(c.end_names())
        self._all = np.ones(self.num_envs, dtype=bool)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._rngs = [np.random.default_rng(i) for i in range(self.num_envs)]
        self._episode_seed = np.zeros(self.num_envs, dtype=np.int64)
        self._episode_route = np.zeros(self.num_envs, dtype=np.int64)

    def _obs(self):
        return {k: v.copy() for k, v in self._views.items()} if self.copy else dict(self._views)

    def _draw_episodes(self, envs, routes=None, seeds=None):
        """The next seed and route of each of `envs` from its generator (or `seeds`, `routes`),
        recorded as their episodes'; returns (seeds, routes)."""
        chosen, seeds = [], list(seeds) if seeds is not None else []
        for k, i in enumerate(envs):
            if len(seeds) <= k:
                seeds.append(int(self._rngs[i].integers(0, 2**31 - 1)))
            route = self._rngs[i].integers(len(self.route_ids)) if routes is None else routes[k]
            chosen.append(int(route))
        self._episode_seed[envs] = seeds
        self._episode_route[envs] = chosen
        return seeds, chosen

    def _new_episodes(self, envs, routes=None, seeds=None):
        """Resets `envs`, each with the next seed and route of its generator (or `seeds`, `routes`)."""
        if not len(envs):
            return []
        seeds, chosen = self._draw_episodes(envs, routes, seeds)
        return self._core.reset(list(map(int, envs)), seeds, chosen, [-1.0] * len(envs))

    def _route_option(self, options, n):
        route = options.get("route")
        if route is None:
            return None
        routes = route if isinstance(route, (list, tuple, np.ndarray)) else [route] * n
        for r in routes:
            if isinstance(r, str) and r not in self.route_ids:
                raise _core.ConfigError(f"reset(): options.route: no route '{r}' in this config; "
                                        f"pick one of: {', '.join(self.route_ids)}")
        return [self.route_ids.index(r) if isinstance(r, str) else int(r) for r in routes]

    def reset(self, *, seed=None, options=None):
        """Per-env seeds: ``seed`` an int (env i gets seed + i) or a list; ``options``:
        ``route`` (an id or index, or one per env) and ``reset_mask`` (reset only those)."""
        options = dict(options or {})
        mask = np.asarray(options.get("reset_mask", self._all), dtype=bool)
        envs = np.flatnonzero(mask)
        first = None
        if seed is not None:
            seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, int) else list(seed)
            if len(seeds) != self.num_envs:
                raise _core.ConfigError(f"reset(): seed: expected an int or {self.num_envs} seeds, got {len(seeds)}")
            for i in envs:
                self._rngs[i] = np.random.default_rng(seeds[i])
            first = [int(seeds[i]) for i in envs]  # the first episodes run the given seeds
        self._new_episodes(envs, self._route_option(options, len(envs)), first)
        self._autoreset[envs] = False
        return self._obs(), self._info(mask, np.zeros(self.num_envs, dtype=bool))

    def _events(self):
        events = np.empty(self.num_envs, dtype=object)
        for i, e in enumerate(self._core.step_events()):
            events[i] = e
        return events

    def _info(self, mask, ended):
        """The vector info of the slots' current state for the envs in `mask`; the episode's
        scores for those in `ended`."""
        r = self._r
        info = {"events": self._events(), "route_completion": r["route_completion"].copy(),
                "affected_by_red_light": r["affected_by_red_light"] != 0, "end": self._end_names[r["end"]],
                "tick": r["tick"].copy(), "seed": self._episode_seed.copy(), "route": self._episode_route.copy()}
        if self._expert:
            info["expert_action"] = r["expert_action"].copy()
        for key in list(info):
            info["_" + key] = mask.copy()
        if ended.any():
            for key in ("driving_score", "infraction_score"):
                info[key] = np.where(ended, r[key], 0.0)
                info["_" + key] = ended.copy()
        return info

    def step(self, actions):
        actions = np.asarray(actions, dtype=np.float32)
        next_step = self.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
        # Next-step: envs that ended last step ignore this step's action and start their next
        # episode, reset in the same exchange as the other envs' steps (so the resets overlap).
        pending = self._autoreset.copy() if next_step else np.zeros(self.num_envs, dtype=bool)
        if pending.any():
            envs = np.flatnonzero(pending)
            seeds, routes = self._draw_episodes(envs)
            died = self._core.step_or_reset(actions, list(map(int, envs)), seeds, routes, [-1.0] * len(envs))
        else:
            died = self._core.step(actions)
        pending &= ~died
        fresh = pending | died
        if died.any():
            self._new_episodes(np.flatnonzero(died))
        r = self._r
        rewards = r["reward"].astype(np.float64)
        terminated, truncated = r["terminated"] != 0, r["truncated"] != 0
        rewards[fresh] = 0.0
        terminated[fresh] = False
        truncated[pending] = False
        truncated[died] = True
        done = (terminated | truncated) & ~died
        if next_step or not done.any():
            info = self._info(self._all, done)
        else:
            info = self._same_step_reset(done)
        if died.any():
            info["worker_restarted"], info["_worker_restarted"] = died, died.copy()
            info["restart_reason"] = np.where(died, "env worker died or stopped answering; restarted", "")
            info["_restart_reason"] = died.copy()
        self._autoreset = done if next_step else np.zeros(self.num_envs, dtype=bool)
        return self._obs(), rewards, terminated, truncated, info

    def _same_step_reset(self, done):
        """Same-step autoreset of the `done` envs: their final observation and info first."""
        final_obs = np.full(self.num_envs, None, dtype=object)
        for i in np.flatnonzero(done):
            final_obs[i] = {k: v[i].copy() for k, v in self._views.items()}
        final_info = self._info(done, done)
        self._new_episodes(np.flatnonzero(done))
        info = self._info(self._all, np.zeros(self.num_envs, dtype=bool))
        info.update(final_obs=final_obs, _final_obs=done.copy(), final_info=final_info, _final_info=done.copy())
        return info

    @property
    def restarts(self):
        """Worker restarts so far."""
        return self._core.restarts

    def worker_pid(self, i):
        """The pid of env i's worker process."""
        return self._core.pid(i)

    def close_extras(self, **kwargs):
        if self._core is not None:
            self._core.close()


def make_vec(config="demo", num_envs=4, **kwargs):
    """A gymnasium.vector.VectorEnv of ``num_envs`` worker processes on an experiment config.

    Keyword arguments: ``copy``, ``termination`` (as make), ``autoreset_mode``
    (``gymnasium.vector.AutoresetMode.NEXT_STEP`` or ``SAME_STEP``), ``expert`` (also give the
    autopilot's action for each new state in ``info["expert_action"]``), ``timeout`` (s a worker
    may take per call before it is restarted); any other is a config override as in make.
    """
    return SumodriveVectorEnv(config, num_envs, **kwargs)
