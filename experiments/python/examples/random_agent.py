"""A random agent on sumodrive: one episode with uniformly random actions.

    PYTHONPATH=build/python /usr/bin/python3 experiments/python/examples/random_agent.py \
        --config experiments/configs/smoke.yaml --steps 200
"""

import argparse

import sumodrive


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="demo", help="experiment config (a path or a shipped config's name)")
    p.add_argument("--steps", type=int, default=1000, help="at most this many steps")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    env = sumodrive.make(args.config, traffic={"vehicles": 20, "pedestrians": 20})
    env.action_space.seed(args.seed)
    obs, info = env.reset(seed=args.seed)
    route = info["route"]
    total, steps, events = 0.0, 0, []
    for steps in range(1, args.steps + 1):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        events += info["events"]
        if terminated or truncated:
            break
    print(f"route {route}: {steps} steps, return {total:.2f}, end {info['end']}, "
          f"route completion {info['route_completion']:.3f}, events {[e['type'] for e in events]}")
    env.close()


if __name__ == "__main__":
    main()
