# A cheaper stop-zone classifier for PPO with the predictors in the loop (issue 14 item 3): a
# narrower, shallower EfficientNet (width and depth x 0.5) on the whole front image at half
# resolution (160 x 80; the far-side heads are in rows ~10-75 of 160, across the width).
# Batched in the learner it costs ~6.5 ms of one core per request against the B0's ~37 ms
# (tests/bench/perception_bench.cpp BM_BatchedPredictor). NOT the shipped stop.pt yet: on the
# loaded 2-core machine (load ~18, 6 samples/s) a 300-step run reached, at step 150, validation F1 0.55 (AUC
# 0.85) on 600 frames, and the run was stopped; it needs more steps (max_steps ~1200) on a
# quieter machine before it can replace perception_stop.yaml's model. A second run (700 steps
# x 32 at 80 samples/s, load 4) reached F1 0.51 at step 350 and 0.02 at step 700 (AUC 0.89):
# at this size the heads are 1-2 px, so a larger input or a crop is the next try. crop_bottom can cut the
# bonnet rows off (e.g. 32 with input_height 64) for another ~20 % less work.
#   build/sumodrive train-perception --model stop --config experiments/configs/perception_stop_small.yaml --data runs/dataset --out runs/stop_small
#   build/sumodrive eval-perception --model stop --ckpt runs/stop_small/best.pt --data runs/dataset
model_type: stop
model:
  camera: front
  crop_bottom: 0            # px of the 320 x 160 image cut off at the bottom (0: the whole image)
  input_width: 160          # px: the 320 x 160 image at half resolution
  input_height: 80
  width_multiplier: 0.5
  depth_multiplier: 0.5
  dropout: 0.2
  pos_weight: 3.0           # ~21 % of the frames are positive
  threshold: 0.4
  augment: true
train:
  batch_size: 32
  lr: 2.0e-3                # 1-cycle peak (the paper: Adam 1e-4 for 10 epochs, far beyond this machine's budget)
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 1200           # ~38,000 frames, about one epoch (not yet run to the end here; the stopped run had 300)
  eval_every_steps: 300
  eval_frames: 600
  threads: 2
  seed: 0
