# Desired-route generator (paper: road + lane masks and the next five GNSS targets -> the route
# channel; BCE, Adam 1e-3). Trained on the privileged road/lane planes of the dataset.
#   build/sumodrive train-perception --model route --data runs/dataset --out runs/route
#   build/sumodrive eval-perception --model route --ckpt runs/route/best.pt --data runs/dataset
model_type: route
model:
  d_model: 64
  heads: 4
  self_layers: 1
  cross_layers: 2
  channels: [16, 32, 64]
  input_stride: 4          # the network works at 48 x 48 (a 12 x 12 token grid)
  target_scale_m: 20.0
  pos_weight: 1.0
  target_noise_m: 0.5      # augmentation: GNSS-like noise on the waypoints
  threshold: 0.5
train:
  batch_size: 32
  lr: 1.0e-3               # Adam (paper)
  schedule: constant
  max_steps: 500           # 16,000 frames: half an epoch of the one-hour dataset
  eval_every_steps: 200
  eval_frames: 600
  threads: 2
  seed: 0
