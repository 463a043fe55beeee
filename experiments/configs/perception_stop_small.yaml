# The shipped stop-zone classifier (stop.pt), cheap enough for PPO with the predictors in the loop (issue 14 item 3): a
# narrower, shallower EfficientNet (width and depth x 0.5) on a full-resolution crop of the
# front image, the middle 160 x 64 px of the 320 x 160 image (columns 80-239, rows 24-87):
# where the far-side heads of the ego's own approach are, from 18 m before the stop line to
# standing at it (looked at on the dataset's positive frames). The whole image at half
# resolution (160 x 80) had not trained beyond F1 0.55: the heads were 1-2 px.
# perception_stop.yaml is the paper's EfficientNet-B0 on the whole image (224 x 112).
#   build/sumodrive train-perception --model stop --config experiments/configs/perception_stop_small.yaml --data runs/dataset --out runs/stop_small
#   build/sumodrive eval-perception --model stop --ckpt runs/stop_small/best.pt --data runs/dataset
# Run here on /tmp/ds_hour (2 shared cores, load 18-22, 6.8-7.7 samples/s, 400 steps x 32 in
# 30.3 min): validation F1 on 600 frames 0.40 / 0.04 / 0.925 / 0.846 at steps 100-400 (AUC 0.91
# / 0.86 / 0.997 / 0.986); best.pt (step 300, 23.7 min) on the whole validation split (3,246
# frames, 350 positives): F1 0.899 at 0.4 (precision 0.859, recall 0.943), AUC 0.994 (the B0 on
# the same frames: F1 0.905, precision 0.842, recall 0.977, AUC 0.998). Fine-tuned from it with
# perception_stop_small_finetune.yaml (200 steps x 32 at lr 2e-4, 11.1 min at load ~12), exported
# --half (1.4 MB): F1 0.914 (precision 0.885, recall 0.946), AUC 0.994 on the 3,246 frames. That
# is the shipped experiments/models/stop.pt. Cost, batched, 1 thread (bench_perception
# BM_BatchedPredictor/2, CPU time, back to back with the B0 at load 21): 10.6-11.1 / 7.2-8.7 /
# 7.4-8.1 ms per request at batch 1 / 4 / 8 against the B0's 36-37 / 41-49 / 35-39 (4.6-5.6x).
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
  lr: 1.0e-3                # 1-cycle peak
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 400            # ~12,800 frames (0.4 epoch), sized for this loaded 2-core machine
  eval_every_steps: 100
  eval_frames: 600
  threads: 2
  seed: 0
