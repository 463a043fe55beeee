"""An episode's hash seen through the Python API, comparable with the C++ reference run's.

``episode_hash(env, route, seed, actions)`` resets ``env`` (a sumodrive.make env) on ``route``
with ``seed``, steps ``actions`` (T, 2) until the episode ends, and hashes every step's BEV and
measurement bytes, reward and events; ``_core.reference_episode_hash`` builds the same lines
straight from the C++ DrivingEnv, so equal hashes mean the Python API changes nothing.
"""

import numpy as np

from sumodrive import _core


def step_digest(obs, reward, events):
    """One step's line: the hashes of the BEV and measurement bytes, the reward, the events."""
    line = _core.stable_hash(np.ascontiguousarray(obs["bev"]).tobytes()) + " "
    line += _core.stable_hash(np.ascontiguousarray(obs["measurements"], dtype=np.float32).tobytes())
    line += " %.17g" % reward
    for e in events:
        line += " %s@%.6f:%d" % (e["type"], e["t"], e["actor"])
    return line + "\n"


def episode_hash(env, route, seed, actions):
    """{"hash": 16 hex digits, "steps": n} of the episode (as _core.reference_episode_hash)."""
    obs, _ = env.reset(seed=seed, options={"route": route})
    lines = [step_digest(obs, 0.0, [])]
    steps = 0
    for a in np.asarray(actions, dtype=np.float64):
        obs, reward, terminated, truncated, info = env.step(a)
        lines.append(step_digest(obs, reward, info["events"]))
        steps += 1
        if terminated or truncated:
            break
    return {"hash": _core.stable_hash("".join(lines).encode()), "steps": steps}
