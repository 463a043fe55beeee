# ROACH's PPO expert sized for this 2-core CPU: one hour of training on the three bundled towns.
#   build/sumodrive train --config experiments/configs/ppo_cpu.yaml --out runs/expert [--resume]
# Changes from the paper (ppo_paper.yaml), and why:
#  - BEV 96x96 at 2.5 px/m over the same 38.4 m (4x fewer pixels; the convolutions dominate);
#  - 6 envs x 384 steps per update, 1 epoch: the PPO update is most of a training run's time on
#    2 cores (README "PPO throughput"; 1 epoch made the end-to-end rate 3.3x that of 4 epochs),
#    so a higher, constant learning rate of 2e-4 (ROACH's KL stop kept; its lr halving after every
#    8 KL stops had cut a 2e-4 start to 2.5e-5 within 350 k steps and the return stalled);
#  - the Beta heads start at Beta(2, 2) (gentle actions around zero) instead of uniform;
#  - the three bundled towns, worker i in towns[i mod 3] (ROACH: one town per env), on random
#    routes (the test routes are removed); 10-70 vehicles and 10-70 pedestrians per episode
#    instead of 100-160 / 120-300 (small towns; the evaluation's 60/60 inside the range);
#    episodes start 0-150 m into their route, so more of the driving is at junctions;
#  - an imitation term (not in ROACH): on the states the policy visits, -log pi(autopilot's
#    action), weight 1, kept nearly constant over the hour (decay over 10 M steps). Pure PPO
#    from scratch reached DS 0.23 in two hours here (README); the autopilot's labels on the
#    policy's own states (DAgger-style) taught it to follow routes through turns within 100 k steps;
#  - target_kl 0.03 instead of 0.015: at 0.015 half the updates stopped after one epoch;
#  - a time budget of 3600 s (one invocation) instead of 10 M steps; no evaluation between
#    updates (it would take minutes of the hour): the last checkpoint is the result.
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
  value_coef: 0.01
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
