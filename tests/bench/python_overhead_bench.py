"""The Python package's overhead, measured in one run (not run by CTest):

    PYTHONPATH=build/python:../shared/third_party/gymnasium-1.3.0 /usr/bin/python3 \
        tests/bench/python_overhead_bench.py [--config demo] [--steps 1000] [--vec-steps 300] [--envs 4] \
        [--rounds 5] [--chunk 10]

1. privileged env: steps/s of DrivingEnv::Step alone in C++, driven by the autopilot (as
   `sumodrive bench`'s privileged_env stage, leaderboard terminations), and of
   ``sumodrive.make(...).step`` from Python with the same actions (the autopilot's, via
   expert_action, not timed); the ratio is Python's time per step over C++'s.
   One env (libsumo allows one per process) is stepped by both sides in turns of ``--chunk``
   steps (alternating which goes first), ``--steps`` steps per side in each of ``--rounds`` rounds.
2. vector env: env steps/s of ``sumodrive.make_vec`` from Python (all envs stepped with
   (0.5, 0), next-step autoreset, ``reset(seed=0)``), and of the C++ VecEnv over the package's
   workers on the same episodes (the seeds and routes the Python run drew, each finished env
   reset at once as the trainer does). Both run side by side (4 + 4 worker processes) and take
   turns of ``--chunk`` steps (alternating which goes first), so that the load of a shared
   machine falls on both alike; ``--rounds`` rounds of ``--vec-steps`` steps per side (each
   round from ``reset(seed=0)``, the same episodes): the ratio per round, its median, min and max.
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


def python_steps(env, steps, seed):
    """Seconds of ``env.step`` alone over `steps` autopilot steps; the last episode's seed."""
    seconds = 0.0
    for _ in range(steps):
        action = env.expert_action()
        t0 = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        seconds += time.perf_counter() - t0
        if terminated or truncated:
            seed += 1
            env.reset(seed=seed, options={"route": seed % len(env.route_ids)})
    return seconds, seed


def privileged_rounds(config, overrides, args):
    """(C++, Python) steps/s per round: one env (libsumo allows one per process) stepped by
    both sides in turns of --chunk steps, alternating which goes first."""
    env = sumodrive.make(config, termination="leaderboard", **overrides)
    rounds = []
    for r in range(args.rounds):
        env.reset(seed=0, options={"route": 0})
        py_seconds = cpp_seconds = 0.0
        seed = 0
        for k, start in enumerate(range(0, args.steps, args.chunk)):
            n = min(args.chunk, args.steps - start)
            if k % 2:
                cpp_seconds += _core.timed_expert_steps(env.unwrapped._core, n, 1000000 * (r + 1) + k)
            seconds, seed = python_steps(env, n, seed)
            py_seconds += seconds
            if not k % 2:
                cpp_seconds += _core.timed_expert_steps(env.unwrapped._core, n, 1000000 * (r + 1) + k)
        rounds.append((args.steps / cpp_seconds, args.steps / py_seconds))
    env.close()
    return {"cpp_steps_per_second": [round(c, 1) for c, _ in rounds],
            "python_steps_per_second": [round(p, 1) for _, p in rounds],
            "python_time_over_cpp": [round(c / p, 3) for c, p in rounds],
            "median_time_ratio": round(float(np.median([c / p for c, p in rounds])), 3),
            "max_time_ratio": round(max(c / p for c, p in rounds), 3)}


def make_vec_episodes(env, steps):
    """An untimed run of make_vec as the bench steps it: per env the (seed, route) of each episode."""
    _, info = env.reset(seed=0)
    episodes = [[(int(s), int(r))] for s, r in zip(info["seed"], info["route"])]
    actions = np.tile(np.array([[0.5, 0.0]], np.float32), (env.num_envs, 1))
    for _ in range(steps):
        info = env.step(actions)[4]
        for i in np.flatnonzero(info["tick"] == 0):  # an episode started this step
            episodes[i].append((int(info["seed"][i]), int(info["route"][i])))
    return episodes


def vec_round(env, ref, args):
    """One round: `vec_steps` steps of each side in chunks, alternating which goes first."""
    env.reset(seed=0)  # the episodes of make_vec_episodes again
    actions = np.tile(np.array([[0.5, 0.0]], np.float32), (env.num_envs, 1))
    py_seconds = cpp_seconds = 0.0
    for k, start in enumerate(range(0, args.vec_steps, args.chunk)):
        n = min(args.chunk, args.vec_steps - start)
        if k % 2:
            cpp_seconds += ref.run(n)
        t0 = time.perf_counter()
        for _ in range(n):
            env.step(actions)
        py_seconds += time.perf_counter() - t0
        if not k % 2:
            cpp_seconds += ref.run(n)
    steps = args.vec_steps * env.num_envs
    return steps / cpp_seconds, steps / py_seconds


def vec_rounds(config, overrides, args):
    """The vector env, Python and C++ side by side on the same episodes, interleaved in chunks."""
    env = sumodrive.make_vec(config, args.envs, **overrides)
    episodes = make_vec_episodes(env, args.vec_steps)
    # The C++ side replays them (from the start each round: one reference per round).
    rounds = []
    for _ in range(args.rounds):
        gc.collect()
        ref = _core.VecEnvReference(WORKER, config, overrides_yaml(overrides), args.envs, episodes)
        rounds.append(vec_round(env, ref, args))
        del ref
    env.close()
    ratios = sorted(py / cpp for cpp, py in rounds)
    return {"cpp_steps_per_second": [round(c, 1) for c, _ in rounds],
            "python_steps_per_second": [round(p, 1) for _, p in rounds],
            "python_rate_over_cpp": [round(p / c, 3) for c, p in rounds],
            "median_ratio": round(float(np.median(ratios)), 3), "min_ratio": round(ratios[0], 3),
            "max_ratio": round(ratios[-1], 3), "episodes_per_env": [len(e) for e in episodes]}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="demo")
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--vec-steps", type=int, default=300)
    p.add_argument("--envs", type=int, default=4)
    p.add_argument("--rounds", type=int, default=5, help="rounds of each measurement (vector env: --vec-steps per side per round)")
    p.add_argument("--chunk", type=int, default=10, help="vector env steps per turn of a side within a round")
    args = p.parse_args()
    config = resolve_config(args.config)
    overrides = {}
    privileged = privileged_rounds(config, overrides, args)
    vec = vec_rounds(config, overrides, args)
    print(json.dumps({
        "config": config, "cores": os.cpu_count(), "steps": args.steps, "vec_steps": args.vec_steps,
        "envs": args.envs,
        "privileged_env": privileged,
        "vector_env": vec,
    }, indent=2))


if __name__ == "__main__":
    main()
