"""The Python package's overhead, measured in one run (not run by CTest):

    PYTHONPATH=build/python:../shared/third_party/gymnasium-1.3.0 /usr/bin/python3 \
        tests/bench/python_overhead_bench.py [--config demo] [--steps 1000] [--vec-steps 300] [--envs 4]

1. privileged env: steps/s of DrivingEnv::Step alone in C++, driven by the autopilot (as
   `sumodrive bench`'s privileged_env stage, leaderboard terminations), then of
   ``sumodrive.make(...).step`` from Python on the same config, routes and actions (the
   autopilot's, via expert_action, not timed); the ratio is C++ time per step over Python's.
2. vector env: env steps/s of the C++ VecEnv over the package's workers (all envs stepped with
   (0.5, 0), finished envs reset), then of ``sumodrive.make_vec`` from Python doing the same.
Prints one JSON object; the README's table comes from it.
"""

import argparse
import gc
import json
import os
import time

import numpy as np

import sumodrive
from sumodrive import _core
from sumodrive.config import overrides_yaml, resolve_config
from sumodrive.vector import WORKER


def python_privileged_rate(config, overrides, steps):
    env = sumodrive.make(config, termination="leaderboard", **overrides)
    env.reset(seed=0, options={"route": 0})
    seconds, seed = 0.0, 0
    for _ in range(steps):
        action = env.expert_action()
        t0 = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        seconds += time.perf_counter() - t0
        if terminated or truncated:
            seed += 1
            env.reset(seed=seed, options={"route": seed % len(env.route_ids)})
    env.close()
    return steps / seconds


def python_vec_rate(config, overrides, num_envs, steps):
    env = sumodrive.make_vec(config, num_envs, **overrides)
    env.reset(seed=0)
    actions = np.tile(np.array([[0.5, 0.0]], np.float32), (num_envs, 1))
    t0 = time.perf_counter()
    for _ in range(steps):
        env.step(actions)
    rate = steps * num_envs / (time.perf_counter() - t0)
    env.close()
    return rate


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="demo")
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--vec-steps", type=int, default=300)
    p.add_argument("--envs", type=int, default=4)
    args = p.parse_args()
    config = resolve_config(args.config)
    overrides = {}
    cpp = _core.privileged_env_rate(config, overrides_yaml(overrides), args.steps)
    gc.collect()
    py = python_privileged_rate(config, overrides, args.steps)
    cpp_vec = _core.vec_env_rate(WORKER, config, overrides_yaml(overrides), args.envs, args.vec_steps)
    py_vec = python_vec_rate(config, overrides, args.envs, args.vec_steps)
    print(json.dumps({
        "config": config, "cores": os.cpu_count(), "steps": args.steps, "vec_steps": args.vec_steps,
        "envs": args.envs,
        "privileged_env": {"cpp_steps_per_second": round(cpp, 1), "python_steps_per_second": round(py, 1),
                           "python_time_over_cpp": round(cpp / py, 3)},
        "vector_env": {"cpp_steps_per_second": round(cpp_vec, 1), "python_steps_per_second": round(py_vec, 1),
                       "python_rate_over_cpp": round(py_vec / cpp_vec, 3)},
    }, indent=2))


if __name__ == "__main__":
    main()
