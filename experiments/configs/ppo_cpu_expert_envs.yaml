# ppo_cpu.yaml with two expert-driven envs (DAgger's beta): envs 0 and 1 (town01, town02) execute
# the autopilot's action, and their steps feed the imitation term only. Tried 2026-12-18 for the
# labels at red lights and stop signs the policy's own envs rarely reach; in one hour it scored
# DS 0.29 / 0.38 / 0.70 on the three towns against 0.24 / 0.43 / 0.78 without (README "Three towns
# in one hour"): no gain, so ppo_cpu.yaml keeps expert_envs 0.
#   build/sumodrive train --config experiments/configs/ppo_cpu_expert_envs.yaml --out runs/expert_envs
scenario:
  network: town01  # the learner's own env (observation shape); the workers drive ppo.towns
  random_routes: {count: 200, min_length: 200, max_length: 900, seed: 17}
traffic: {vehicles: 60, pedestrians: 60}  # evaluation traffic (the demo's)
bev: {size: 96, pixels_per_meter: 2.5}
ppo:
  towns: [town01, town02, town03]
  n_envs: 6
  n_steps: 384
  batch_size: 256
  epochs: 1  # measured: scripts/bench/train_throughput (README "PPO throughput")
  learning_rate: 2.0e-4
  kl_stops_per_halving: 0  # constant learning rate (see the README: ROACH's halving stalled it)
  init_concentration: 2.0
  total_steps: 10000000
  checkpoint_every: 5
  eval_every: 0
  threads: 2
  vehicles: [10, 70]
  pedestrians: [10, 70]
  start_offset: [0, 150]  # start part-way along the route: more junctions per step
  imitation_coef: 1.0
  imitation_decay_steps: 10000000
  expert_envs: 2  # envs 0, 1 (town01, town02) driven by the autopilot: labels at red lights and stops
  target_kl: 0.03
  time_budget: 3600
