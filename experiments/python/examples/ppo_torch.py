"""A small single-file PPO in PyTorch on sumodrive.make_vec (a starting point, not ROACH's).

    PYTHONPATH=build/python /usr/bin/python3 experiments/python/examples/ppo_torch.py \
        --config experiments/configs/smoke.yaml --envs 4 --updates 3

Actor-critic: a small CNN on the BEV plus the measurements; Gaussian actions squashed to
[-1, 1] by clipping; GAE(lambda) advantages; the clipped surrogate loss. The vector env's
next-step autoreset is followed: the step after an episode's end is a reset, not a transition.
"""

import argparse
import time

import numpy as np
import torch
from torch import nn

import sumodrive


class ActorCritic(nn.Module):
    def __init__(self, channels, size, measurements):
        super().__init__()
        self.cnn = nn.Sequential(
            nn.Conv2d(channels, 16, 5, stride=4), nn.ReLU(),
            nn.Conv2d(16, 32, 3, stride=2), nn.ReLU(), nn.Flatten())
        with torch.no_grad():
            n = self.cnn(torch.zeros(1, channels, size, size)).shape[1]
        self.body = nn.Sequential(nn.Linear(n + measurements, 128), nn.ReLU())
        self.mu, self.value = nn.Linear(128, 2), nn.Linear(128, 1)
        self.log_std = nn.Parameter(torch.full((2,), -0.5))

    def forward(self, bev, meas):
        h = self.body(torch.cat([self.cnn(bev.float() / 255.0), meas], dim=1))
        return torch.distributions.Normal(self.mu(h), self.log_std.exp()), self.value(h).squeeze(1)


def collect(env, net, obs, steps, started):
    """`steps` vector steps; tensors of the rollout and the last observation."""
    buf = {k: [] for k in ("bev", "meas", "act", "logp", "rew", "done", "val", "valid")}
    for _ in range(steps):
        bev, meas = torch.as_tensor(np.array(obs["bev"])), torch.as_tensor(np.array(obs["measurements"]))
        with torch.no_grad():
            dist, val = net(bev, meas)
            act = dist.sample()
        obs, rew, term, trunc, _ = env.step(act.clamp(-1, 1).numpy())
        for k, v in (("bev", bev), ("meas", meas), ("act", act), ("logp", dist.log_prob(act).sum(1)),
                     ("rew", torch.as_tensor(rew, dtype=torch.float32)),
                     ("done", torch.as_tensor(term | trunc, dtype=torch.float32)), ("val", val),
                     ("valid", torch.as_tensor(~started, dtype=torch.float32))):
            buf[k].append(v)
        started = term | trunc  # next step resets these envs (next-step autoreset)
    return {k: torch.stack(v) for k, v in buf.items()}, obs, started


def advantages(b, last_val, gamma, lam):
    adv = torch.zeros_like(b["rew"])
    gae = torch.zeros_like(last_val)
    for t in reversed(range(len(b["rew"]))):
        next_val = last_val if t == len(b["rew"]) - 1 else b["val"][t + 1]
        nonterminal = 1.0 - b["done"][t]
        delta = b["rew"][t] + gamma * next_val * nonterminal - b["val"][t]
        gae = delta + gamma * lam * nonterminal * gae
        adv[t] = gae
    return adv


def update(net, opt, b, adv, epochs, clip):
    flat = {k: v.flatten(0, 1) for k, v in b.items()}
    adv, ret = adv.flatten(), (adv + b["val"]).flatten()
    keep = flat["valid"] > 0
    adv = (adv - adv[keep].mean()) / (adv[keep].std() + 1e-8)
    for _ in range(epochs):
        dist, val = net(flat["bev"], flat["meas"])
        ratio = (dist.log_prob(flat["act"]).sum(1) - flat["logp"]).exp()
        surrogate = torch.min(ratio * adv, ratio.clamp(1 - clip, 1 + clip) * adv)
        loss = (-(surrogate + 0.01 * dist.entropy().sum(1)) + 0.5 * (val - ret) ** 2)[keep].mean()
        opt.zero_grad()
        loss.backward()
        nn.utils.clip_grad_norm_(net.parameters(), 0.5)
        opt.step()
    return float(loss)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="smoke")
    p.add_argument("--envs", type=int, default=4)
    p.add_argument("--updates", type=int, default=3)
    p.add_argument("--steps", type=int, default=32, help="vector steps per update")
    p.add_argument("--epochs", type=int, default=3)
    p.add_argument("--bev", type=int, default=64, help="BEV side in px (the config's bev.size)")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    env = sumodrive.make_vec(args.config, args.envs, bev={"size": args.bev, "pixels_per_meter": 5.0 * args.bev / 192},
                             traffic={"vehicles": 10, "pedestrians": 10})
    space = env.single_observation_space
    net = ActorCritic(space["bev"].shape[0], args.bev, space["measurements"].shape[0])
    opt = torch.optim.Adam(net.parameters(), lr=3e-4)
    obs, _ = env.reset(seed=args.seed)
    started = np.zeros(args.envs, dtype=bool)
    t0 = time.monotonic()
    for u in range(1, args.updates + 1):
        b, obs, started = collect(env, net, obs, args.steps, started)
        with torch.no_grad():
            _, last_val = net(torch.as_tensor(np.array(obs["bev"])), torch.as_tensor(np.array(obs["measurements"])))
        adv = advantages(b, last_val, 0.99, 0.9)
        loss = update(net, opt, b, adv, args.epochs, 0.2)
        print(f"update {u}: mean reward {float(b['rew'].mean()):+.3f}, loss {loss:.3f}, "
              f"{u * args.steps * args.envs / (time.monotonic() - t0):.0f} env steps/s", flush=True)
    env.close()


if __name__ == "__main__":
    main()
