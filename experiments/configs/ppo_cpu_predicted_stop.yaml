# ppo_cpu.yaml's expert with the stop zone from the stop classifier (stop.pt), for the collect rate with
# the predictors in the loop (issue 14 item 3): 4 workers, short rollouts, a few updates; the
# workers' model requests are batched in the learner. The rate is train_log.csv's
# collect_steps_per_s.
#   build/sumodrive train --config experiments/configs/ppo_cpu_predicted_stop.yaml --out runs/rate_stop --updates 3
# Measured (collect_steps_per_s, batched in the learner, 2 shared cores, load 21-22, back to
# back): EfficientNet-B0 stop.pt (224 x 112) 2.2, 2.3 env steps/s; the crop model of
# perception_stop_small.yaml (160 x 64 window, width/depth 0.5) 7.5, 9.4. All-GT sources with
# cameras on: 26.1, 23.2, 24.3 (load 21-22). The issue asks >= 150.
scenario:
  network: town01
  random_routes: {count: 200, min_length: 200, max_length: 900, seed: 17}
traffic: {vehicles: 60, pedestrians: 60}
bev: {size: 96, pixels_per_meter: 2.5}
cameras:
  detail: medium
  lights: far_side  # as the dataset the models were trained on
observation: {stop_zone: predicted_binary}
ppo:
  towns: [town01, town02, town03]
  n_envs: 4
  n_steps: 64
  batch_size: 256
  epochs: 1
  learning_rate: 2.0e-4
  kl_stops_per_halving: 0
  init_concentration: 2.0
  total_steps: 10000000
  checkpoint_every: 5
  eval_every: 0
  threads: 2
  vehicles: [10, 70]
  pedestrians: [10, 70]
  start_offset: [0, 150]
  imitation_coef: 1.0
  imitation_decay_steps: 10000000
  target_kl: 0.03
