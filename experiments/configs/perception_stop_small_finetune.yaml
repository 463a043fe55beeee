# Second stage of the shipped stop classifier (experiments/models/stop.pt): perception_stop_small.yaml's
# best.pt fine-tuned at a low learning rate, as perception_stop_finetune.yaml does for the B0.
#   build/sumodrive train-perception --model stop --config experiments/configs/perception_stop_small_finetune.yaml --data runs/dataset --out runs/stop_small_finetune
#   build/sumodrive export-perception --ckpt runs/stop_small_finetune/best.pt --out experiments/models/stop.pt --half
# Run here on /tmp/ds_hour (200 steps x 32, 11.1 min, load ~12): validation F1 0.873 / 0.925 on
# 600 frames at steps 100 / 200; the half export on the whole split (3,246 frames) F1 0.914, AUC 0.994.
model_type: stop
model:
  camera: front
  crop_top: 24              # px of the 320 x 160 image cut off on each side: a 160 x 64 window
  crop_bottom: 72
  crop_left: 80
  crop_right: 80
  input_width: 160          # px: the window at full resolution (no resize)
  input_height: 64
  width_multiplier: 0.5
  depth_multiplier: 0.5
  dropout: 0.2
  pos_weight: 3.0           # ~10-20 % of the frames are positive
  threshold: 0.4
  augment: true
train:
  batch_size: 32
  lr: 2.0e-4
  pct_start: 0.1
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 200
  eval_every_steps: 100
  eval_frames: 600
  threads: 2
  seed: 1
  init_from: ../../runs/stop_small/best.pt
