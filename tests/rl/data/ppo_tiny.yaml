# A tiny PPO run for the tests: two workers, 16-step rollouts, a 48 px BEV.
scenario:
  network: town01
  routes: train
traffic: {vehicles: 5, pedestrians: 5}
bev: {size: 48, pixels_per_meter: 1.25}
ppo:
  n_envs: 2
  n_steps: 16
  batch_size: 16
  epochs: 2
  learning_rate: 1.0e-3
  checkpoint_every: 1
  eval_every: 0
  threads: 1
  vehicles: [0, 5]
  pedestrians: [0, 5]
  seed: 3
  start_offset: [0, 1500]  # many starts clamp to the route end: episodes end within the tiny rollouts
