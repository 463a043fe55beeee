# BEV segmentation, static variant (road, lane): the paper's "predicted static" channels, at the
# CPU expert's BEV geometry (96 x 96 at 2.5 px/m: the same 38.4 m as ROACH's 192 at 5) and sized
# for PPO with the predictor in the loop (about 5x cheaper per request than the 192 px model).
#   build/sumodrive train-perception --model bev --data /tmp/ds_hour --out runs/bev_static --time-budget 2100
#   build/sumodrive eval-perception --model bev --ckpt runs/bev_static/best.pt --data /tmp/ds_hour --max-frames 1000
#   build/sumodrive export-perception --ckpt runs/bev_static/best.pt --out experiments/models/bev_static.pt --half
# Keys: experiments/configs/README.md ("train-perception"). The camera rig comes from the dataset;
# its 192 px labels are downsampled 2 x 2 -> 1 (lane: any pixel; road: at least half).
model_type: bev
model:
  classes: [road, lane]
  bev_size: 96              # px, the output geometry (an env at 192 / 5 px/m gets it resampled)
  bev_pixels_per_meter: 2.5
  input_width: 160          # px: the 320 x 160 cameras halved
  input_height: 80
  encoder_channels: [16, 16, 32, 48]
  blocks_per_stage: 1
  coarse_channels: 16
  fine_channels: 8
  grid_rows: 24             # voxel cells (1.6 m), a quarter of the 96 x 96 BEV
  grid_cols: 24
  heights_m: [0.0, 1.0]
  decoder_channels: [16, 32, 48]
  refine_channels: 8
  pos_weight: [1.0, 8.0]    # paper: lane 8
  threshold: 0.5
  augment: true
  calibrate: true          # per-class thresholds for the best IoU on training frames, before each validation
train:
  batch_size: 8
  lr: 3.0e-3                # 1-cycle peak
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 640           # sized for 35 min on this shared 2-core machine (~3 samples/s)
  frame_stride: 2
  eval_every_steps: 320
  eval_frames: 200
  checkpoint_every_s: 300
  threads: 2
  seed: 0
