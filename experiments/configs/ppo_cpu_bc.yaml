# ppo_cpu.yaml with behaviour cloning of the autopilot first (not in ROACH; README "Behaviour
# cloning first"): for the first 24 updates (55 k transitions, about 3 minutes) all six envs drive
# the autopilot (each step the untrained policy's sample instead with probability 0.1, which
# perturbs the states as DART does), then 5,000 minibatches of 256 fit the policy to the
# autopilot's labels on them (about 23 passes, about 20 minutes), then ppo_cpu.yaml's PPO with the
# imitation term for the rest of the hour. The measurements leave out the last applied action
# (observation.previous_action: false): cloned from the autopilot's own driving, the policy
# would otherwise copy its previous brake or throttle instead of reading the BEV.
# Tried 2026-12-18 (one uninterrupted hour, experiments/results/behaviour_cloning/): DS 0.19 /
# 0.38 / 0.49 on the three towns against 0.24 / 0.43 / 0.78 for ppo_cpu.yaml, and the cloned
# policy alone 0.18 / 0.30 / 0.26; both still pass every red light. No gain: ppo_cpu.yaml is unchanged.
#   build/sumodrive train --config experiments/configs/ppo_cpu_bc.yaml --out runs/expert_bc [--resume]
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
  target_kl: 0.03
  time_budget: 3600
  pretrain_updates: 24
  pretrain_steps: 5000
  expert_env_policy_prob: 0.1
observation: {previous_action: false}
