# BEV segmentation, static variant (road, lane): the paper's "predicted static" channels.
#   build/sumodrive train-perception --model bev --data runs/dataset --out runs/bev_static
#   build/sumodrive eval-perception --model bev --ckpt runs/bev_static/best.pt --data runs/dataset
# Keys: experiments/configs/README.md ("train-perception"). The camera rig comes from the dataset.
model_type: bev
model:
  classes: [road, lane]
  input_width: 224          # px: the cameras downscaled (0.7) for speed
  input_height: 112
  encoder_channels: [16, 24, 48, 96]
  blocks_per_stage: 1
  coarse_channels: 32
  fine_channels: 16
  grid_rows: 48             # voxel cells (0.8 m), a quarter of the 192 x 192 BEV
  grid_cols: 48
  heights_m: [0.0, 0.5, 1.0, 1.5]
  decoder_channels: [32, 64, 128]
  refine_channels: 12
  pos_weight: [1.0, 8.0]    # paper: lane 8
  threshold: 0.5
  augment: true
  calibrate: true          # per-class thresholds for the best IoU on training frames, before each validation
train:
  batch_size: 8
  lr: 2.0e-3                # 1-cycle peak
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 1500          # sized for this 2-core machine (~1 h at 3 samples/s with other work)
  frame_stride: 2
  eval_every_steps: 300
  eval_frames: 200
  checkpoint_every_s: 300
  threads: 2
  seed: 0
