# ROACH's PPO expert with the paper's numbers (SPEC.md "PPO"): 6 envs, 192x192 BEV at 5 px/m,
# 2048 steps x 6 envs per update, 20 epochs, lr 1e-5, 10 M env steps, ROACH's busy traffic.
# Sized for a GPU machine; on this 2-core CPU use ppo_cpu.yaml.
#   build/sumodrive train --config experiments/configs/ppo_paper.yaml --out runs/ppo_paper
scenario:
  network: town01
  routes: train
traffic: {vehicles: 60, pedestrians: 60}  # evaluation traffic (the demo's)
bev: {size: 192, pixels_per_meter: 5.0}
ppo:
  n_envs: 6
  n_steps: 2048
  batch_size: 256
  epochs: 20
  learning_rate: 1.0e-5
  adam_eps: 1.0e-5
  gamma: 0.99
  gae_lambda: 0.9
  clip_range: 0.2
  value_coef: 0.5
  entropy_coef: 0.01
  exploration_coef: 0.05
  max_grad_norm: 0.5
  target_kl: 0.015
  kl_stops_per_halving: 8
  exploration_horizon: 100
  total_steps: 10000000
  checkpoint_every: 5
  eval_every: 10
  threads: 2
  device: cpu
  vehicles: [100, 160]
  pedestrians: [120, 300]
  eval: {routes: train, limit: 6, seeds: [0]}
