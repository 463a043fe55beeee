"""sumodrive: urban driving on SUMO with Gymnasium's API.

    import sumodrive
    env = sumodrive.make("demo", traffic={"vehicles": 20})
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Observations are numpy views of the env's own buffers: valid until the next ``step``/``reset``
(``make(..., copy=True)`` returns copies). ``make_vec`` steps one SUMO per worker process.
"""

from sumodrive._core import ConfigError
from sumodrive.config import resolve_config
from sumodrive.env import SumodriveEnv, make
from sumodrive.policy import load_policy
from sumodrive.vector import SumodriveVectorEnv, make_vec

__all__ = [
    "ConfigError",
    "SumodriveEnv",
    "SumodriveVectorEnv",
    "load_policy",
    "make",
    "make_vec",
    "resolve_config",
]
