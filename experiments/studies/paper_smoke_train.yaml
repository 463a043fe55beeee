# The tiny training of experiments/studies/paper_smoke.yaml (as tests/rl/data/ppo_tiny.yaml):
# one PPO update of 2 workers x 16 steps on a 48 px BEV, a few seconds, with a strong, constant
# imitation term over 20 epochs so the agent leaves the start (its episodes end well before the
# timeout an agent standing still waits for). Also the smoke study's base config, whose
# scenario the study's score_set: replaces for scoring.
scenario:
  network: town01
  routes: train
traffic: {vehicles: 0, pedestrians: 0}
bev: {size: 48, pixels_per_meter: 1.25}
ppo:
  n_envs: 2
  n_steps: 16
  batch_size: 16
  epochs: 20
  imitation_coef: 20.0  # constant (imitation_decay_steps 0)
  target_kl: 100.0      # no KL stop: every epoch runs
  learning_rate: 1.0e-3
  total_steps: 32
  checkpoint_every: 1
  eval_every: 0
  threads: 1
  vehicles: [0, 0]
  pedestrians: [0, 0]
  seed: 0
  start_offset: [0, 1500]  # many starts clamp to the route end: episodes end within the tiny rollouts
