# Desired-route generator (paper: road + lane masks and the next five GNSS targets -> the route
# channel; BCE, Adam 1e-3), at the CPU policy's BEV (experiments/configs/ppo_cpu.yaml: 96 x 96 at
# 2.5 px/m, the same 38.4 m as the dataset's 192 x 192 at 5 px/m). Trained on the privileged
# road/lane/route planes of the dataset, each 2 x 2 block of them OR-ed into one pixel (a pixel
# is set when any of its four is). In a 192 px env the model's input and output are resampled.
#   build/sumodrive train-perception --model route --data runs/dataset --out runs/route
#   build/sumodrive eval-perception --model route --ckpt runs/route/best.pt --data runs/dataset
model_type: route
model:
  bev_size: 96             # px (the route channel the model reads and writes)
  bev_pixels_per_meter: 2.5
  d_model: 64
  heads: 4
  self_layers: 1
  cross_layers: 2
  channels: [8, 16, 32, 64]
  input_stride: 2          # the network works at 48 x 48 (0.8 m per px) down to a 6 x 6 token grid
  target_scale_m: 20.0
  pos_weight: 1.0
  target_noise_m: 0.5      # augmentation: GNSS-like noise on the waypoints
  threshold: 0.5
train:
  batch_size: 32
  lr: 1.0e-3               # Adam (paper)
  schedule: constant
  max_steps: 600           # 19,200 frames: 0.6 epochs of the one-hour dataset (the shipped route.pt is this
                           # step's evaluation: a run with max_steps 800 and --time-budget 540 stopped at 721)
  eval_every_steps: 200
  eval_frames: 600
  threads: 2
  seed: 0
