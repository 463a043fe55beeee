# ROACH's PPO expert sized for this 2-core CPU (about two hours of training):
#   build/sumodrive train --config experiments/configs/ppo_cpu.yaml --out runs/expert [--resume]
# Changes from the paper (ppo_paper.yaml), and why:
#  - BEV 96x96 at 2.5 px/m over the same 38.4 m (4x fewer pixels; the convolutions dominate);
#  - 4 envs x 512 steps per update, 1 epoch: 20x fewer gradient passes per sample, so a
#    higher, constant learning rate of 1e-4 (ROACH's KL stop kept; its lr halving after every
#    8 KL stops had cut a 2e-4 start to 2.5e-5 within 350 k steps and the return stalled).
#    The PPO update is most of a training run's time on 2 cores (README "PPO throughput":
#    with 4 epochs, of which 2.5 ran on average before the KL stop, 28 of 48 s per update);
#    1 epoch made the end-to-end rate 3.3x (0.06x -> 0.19x the privileged_env bench rate);
#  - the Beta heads start at Beta(2, 2) (gentle actions around zero) instead of uniform;
#  - random routes of town01 (the test routes are removed), 0-50 vehicles and 0-50
#    pedestrians per episode instead of 100-160 / 120-300 (one small town, not six); episodes
#    start 0-150 m into their route, so more of the driving is at junctions;
#  - an imitation term (not in ROACH): on the states the policy visits, -log pi(autopilot's
#    action), weight 1 decaying linearly to 0 over 2.4 M steps. Pure PPO from scratch reached
#    DS 0.23 in two hours here (README); the autopilot's labels on the policy's own states
#    (DAgger-style) taught it to follow routes through turns within 100 k steps;
#  - target_kl 0.03 instead of 0.015: at 0.015 half the updates stopped after one epoch.
#  The run in the README used 4 epochs throughout, decay 1.2 M and target_kl 0.015 for its
#  first 436 updates (then resumed with decay 2.4 M and target_kl 0.03: red lights were still
#  run at half the imitation weight);
#  - a time budget of 7000 s per invocation (3 M env steps at most) instead of 10 M steps.
scenario:
  network: town01
  random_routes: {count: 200, min_length: 200, max_length: 900, seed: 17}
traffic: {vehicles: 60, pedestrians: 60}  # evaluation traffic (the demo's)
bev: {size: 96, pixels_per_meter: 2.5}
ppo:
  n_envs: 4
  n_steps: 512
  batch_size: 256
  epochs: 1  # measured: scripts/bench/train_throughput (README "PPO throughput")
  learning_rate: 1.0e-4
  kl_stops_per_halving: 0  # constant learning rate (see the README: ROACH's halving stalled it)
  init_concentration: 2.0
  total_steps: 3000000
  checkpoint_every: 5
  eval_every: 20
  threads: 2
  vehicles: [0, 50]
  pedestrians: [0, 50]
  start_offset: [0, 150]  # start part-way along the route: more junctions per step
  imitation_coef: 1.0
  imitation_decay_steps: 2400000
  target_kl: 0.03
  eval: {routes: train, limit: 5, seeds: [0]}
  time_budget: 7000
