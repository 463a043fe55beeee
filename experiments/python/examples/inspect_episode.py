"""Notebook-style look at one autopilot episode: the BEV planes at one moment, and the
episode's speed over time with its events marked (matplotlib, written as PNGs).

    PYTHONPATH=build/python /usr/bin/python3 experiments/python/examples/inspect_episode.py \
        --config experiments/configs/smoke.yaml --out /tmp/inspect
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sumodrive  # noqa: E402

PLANES = ["road", "route", "lane"] + [f"vehicles t-{k}" for k in (3, 2, 1, 0)] + \
    [f"pedestrians t-{k}" for k in (3, 2, 1, 0)] + [f"stop zone t-{k}" for k in (3, 2, 1, 0)]


def drive(env, seed, max_steps, snapshot_step):
    """The autopilot drives one episode; its speeds, events and a BEV snapshot (a copy)."""
    obs, _ = env.reset(seed=seed)
    speeds, events, snapshot = [env.ego_speed], [], obs["bev"].copy()
    for step in range(1, max_steps + 1):
        obs, _, terminated, truncated, info = env.step(env.expert_action())
        speeds.append(env.ego_speed)
        events += info["events"]
        if step == snapshot_step:
            snapshot = obs["bev"].copy()  # the view changes with the next step
        if terminated or truncated:
            break
    return np.array(speeds), events, snapshot, info


def plot_planes(bev, path):
    n = bev.shape[0]
    cols = 5
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(2.2 * cols, 2.2 * ((n + cols - 1) // cols)))
    for k, ax in enumerate(np.ravel(axes)):
        ax.axis("off")
        if k < n:
            ax.imshow(bev[k], cmap="gray", vmin=0, vmax=255)
            ax.set_title(PLANES[k] if n == len(PLANES) else f"plane {k}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def plot_speed(speeds, events, dt, path):
    t = np.arange(len(speeds)) * dt
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.plot(t, speeds, label="ego speed")
    for e in events:
        ax.axvline(e["t"], color="r", alpha=0.5)
        ax.text(e["t"], max(speeds.max(), 1) * 0.9, e["type"], rotation=90, fontsize=7)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed (m/s)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="smoke")
    p.add_argument("--out", required=True, help="folder for bev_planes.png and speed_events.png")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-steps", type=int, default=600)
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    env = sumodrive.make(args.config, termination="leaderboard", traffic={"vehicles": 20, "pedestrians": 20})
    speeds, events, snapshot, info = drive(env, args.seed, args.max_steps, snapshot_step=100)
    plot_planes(snapshot, os.path.join(args.out, "bev_planes.png"))
    plot_speed(speeds, events, env.dt, os.path.join(args.out, "speed_events.png"))
    print(f"{len(speeds) - 1} steps, mean speed {speeds.mean():.2f} m/s, {len(events)} events, "
          f"route completion {info['route_completion']:.3f}")
    env.close()


if __name__ == "__main__":
    main()
