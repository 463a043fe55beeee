#!/usr/bin/python3
"""ROACH's actor-critic and one PPO minibatch update in PyTorch, the reference for
`sumodrive bench --stages learner` (steps_per_second.learner).

Same layers as rl/policy_network.cpp (six convolutions, measurement MLP, joint encoder,
Beta policy head, value head), same minibatch update as rl/ppo_update.cpp (gather a shuffled
minibatch of a synthetic rollout, forward, PPO clipped surrogate + value loss + entropy bonus
+ exploration KL + imitation term, backward, gradient-norm clipping to 0.5, Adam), same
batch and thread count. The Beta log-probability, entropy and KL are the closed forms of
rl/beta_distribution.cpp. Prints `update_samples_per_s=N` (minibatch samples per second of
wall time, after one warm-up epoch over the synthetic rollout of 2 x batch samples).

Give it sumodrive's allocator settings (experiments/main.cpp's mallopt):
  MALLOC_MMAP_THRESHOLD_=536870912 MALLOC_TRIM_THRESHOLD_=1073741824 OMP_WAIT_POLICY=PASSIVE \
    /usr/bin/python3 scripts/bench/roach_net_pytorch.py --size 96 --batch 256 --threads 2
"""
import argparse
import math
import sys
import time

import torch
from torch import nn

CONVS = [(8, 5, 2), (16, 5, 2), (32, 5, 2), (64, 3, 2), (128, 3, 2), (256, 3, 1)]


class RoachPolicy(nn.Module):
    """rl/policy_network.cpp's RoachPolicyImpl."""

    def __init__(self, channels, size, measurements, actions=2, init_concentration=2.0):
        super().__init__()
        layers, c_in, h = [], channels, size
        for out, k, s in CONVS:
            pad = (k - h + 1) // 2 if h < k else 0
            layers += [nn.Conv2d(c_in, out, k, stride=s, padding=pad), nn.ReLU()]
            h = (h + 2 * pad - k) // s + 1
            c_in = out
        layers.append(nn.Flatten())
        self.cnn = nn.Sequential(*layers)
        flatten = c_in * h * h
        self.state = nn.Sequential(nn.Linear(measurements, 256), nn.ReLU(), nn.Linear(256, 256), nn.ReLU())
        self.joint = nn.Sequential(nn.Linear(flatten + 256, 512), nn.ReLU(), nn.Linear(512, 256), nn.ReLU())
        self.policy = nn.Sequential(nn.Linear(256, 256), nn.ReLU(), nn.Linear(256, 256), nn.ReLU())
        self.value = nn.Sequential(nn.Linear(256, 256), nn.ReLU(), nn.Linear(256, 256), nn.ReLU(), nn.Linear(256, 1))
        self.alpha = nn.Linear(256, actions)
        self.beta = nn.Linear(256, actions)
        for m in self.modules():
            if isinstance(m, (nn.Linear, nn.Conv2d)):
                nn.init.orthogonal_(m.weight, math.sqrt(2))
                nn.init.zeros_(m.bias)
        for head in (self.alpha, self.beta):
            nn.init.orthogonal_(head.weight, 0.01)
            nn.init.constant_(head.bias, math.log(math.expm1(init_concentration)))

    def forward(self, bev, measurements):
        f = self.cnn(bev.float().div(255.0))
        z = self.joint(torch.cat([f, self.state(measurements)], 1))
        p = self.policy(z)
        alpha = nn.functional.softplus(self.alpha(p)) + 1e-4
        beta = nn.functional.softplus(self.beta(p)) + 1e-4
        return alpha, beta, self.value(z).squeeze(1)


def log_beta_fn(a, b):
    return torch.lgamma(a) + torch.lgamma(b) - torch.lgamma(a + b)


def log_prob(a, b, x):
    x = x.clamp(1e-6, 1 - 1e-6)
    return (a - 1) * torch.log(x) + (b - 1) * torch.log1p(-x) - log_beta_fn(a, b)


def entropy(a, b):
    return (log_beta_fn(a, b) - (a - 1) * torch.digamma(a) - (b - 1) * torch.digamma(b) +
            (a + b - 2) * torch.digamma(a + b))


def beta_kl(a1, b1, a2, b2):
    return (log_beta_fn(a2, b2) - log_beta_fn(a1, b1) + (a1 - a2) * torch.digamma(a1) + (b1 - b2) * torch.digamma(b1) +
            (a2 - a1 + b2 - b1) * torch.digamma(a1 + b1))


def synthetic_rollout(n, channels, size, measurements, gen):
    """A rollout of n samples with the value ranges of a real one (seeded)."""
    u = lambda *shape: torch.rand(*shape, generator=gen)
    return {
        'bev': torch.randint(0, 256, (n, channels, size, size), generator=gen, dtype=torch.uint8),
        'measurements': u(n, measurements),
        'actions': u(n, 2) * 0.98 + 0.01,
        'log_probs': u(n) - 1.0,
        'advantages': u(n) * 2 - 1,
        'returns': u(n) * 2 - 1,
        'old_alpha': u(n, 2) + 1.5,
        'old_beta': u(n, 2) + 1.5,
        'explore_alpha': torch.full((n, 2), 2.5),
        'explore_beta': torch.ones(n, 2),
        'explore_mask': (u(n, 2) < 0.1).float(),
        'expert_actions': u(n, 2) * 0.96 + 0.02,
        'expert_mask': torch.ones(n),
    }


def ppo_loss(policy, mb, clip=0.2, value_coef=0.5, entropy_coef=0.01, exploration_coef=0.05, imitation_coef=1.0):
    """rl/ppo_update.cpp's PpoLoss."""
    a, b, value = policy(mb['bev'], mb['measurements'])
    lp = log_prob(a, b, mb['actions']).sum(1)
    adv = mb['advantages']
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    ratio = torch.exp(lp - mb['log_probs'])
    policy_loss = -torch.min(ratio * adv, torch.clamp(ratio, 1 - clip, 1 + clip) * adv).mean()
    value_loss = nn.functional.mse_loss(value, mb['returns'])
    ent = entropy(a, b).sum(1).mean()
    explore = (beta_kl(a, b, mb['explore_alpha'], mb['explore_beta']) * mb['explore_mask']).sum(1).mean()
    labelled = mb['expert_mask'].sum().clamp_min(1.0)
    imitation = -(log_prob(a, b, mb['expert_actions']).sum(1) * mb['expert_mask']).sum() / labelled
    total = policy_loss + value_coef * value_loss - entropy_coef * ent + exploration_coef * explore
    total = total + imitation_coef * imitation
    with torch.no_grad():
        kl = beta_kl(mb['old_alpha'], mb['old_beta'], a.detach(), b.detach()).sum(1).mean()
        clip_fraction = ((ratio.detach() - 1).abs() > clip).float().mean()
    return total, [policy_loss, value_loss, ent, explore, imitation, clip_fraction, kl]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--size', type=int, default=96, help='BEV size, px (square)')
    ap.add_argument('--channels', type=int, default=15)
    ap.add_argument('--measurements', type=int, default=6)
    ap.add_argument('--batch', type=int, default=256, help='minibatch size (ppo.batch_size)')
    ap.add_argument('--threads', type=int, default=2, help='intra-op threads (ppo.threads)')
    ap.add_argument('--minibatches', type=int, default=20, help='timed minibatch updates')
    ap.add_argument('--rollout', type=int, default=0, help='synthetic rollout samples (default 2 x batch)')
    args = ap.parse_args()
    args.rollout = args.rollout or 2 * args.batch
    for name in ('size', 'channels', 'measurements', 'batch', 'threads', 'minibatches', 'rollout'):
        if getattr(args, name) <= 0:
            sys.exit(f'roach_net_pytorch.py: --{name} must be positive, got {getattr(args, name)}')
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    gen = torch.Generator().manual_seed(1)
    n = max(args.rollout, args.batch)
    data = synthetic_rollout(n, args.channels, args.size, args.measurements, gen)
    policy = RoachPolicy(args.channels, args.size, args.measurements)
    optimizer = torch.optim.Adam(policy.parameters(), lr=1e-4, eps=1e-5)

    def epoch(count):
        """rl/ppo_update.cpp's epoch: one permutation, then `count` minibatches of it."""
        perm = torch.randperm(n, generator=gen)
        for k in range(count):
            idx = perm[(k * args.batch) % (n - args.batch + 1):][:args.batch]
            mb = {key: v.index_select(0, idx) for key, v in data.items()}
            total, stats = ppo_loss(policy, mb)
            optimizer.zero_grad()
            total.backward()
            nn.utils.clip_grad_norm_(policy.parameters(), 0.5)
            optimizer.step()
            [s.item() for s in stats]

    per_epoch = n // args.batch
    epoch(per_epoch)  # warm-up
    epochs = (args.minibatches + per_epoch - 1) // per_epoch
    t0 = time.perf_counter()
    for _ in range(epochs):
        epoch(per_epoch)
    seconds = time.perf_counter() - t0
    args.minibatches = epochs * per_epoch
    print(f'update_samples_per_s={args.minibatches * args.batch / seconds:.1f}')


if __name__ == '__main__':
    main()
