# BEV segmentation, four classes (road, lane, vehicle, pedestrian; the current-time planes), the
# architecture and geometry of perception_bev.yaml. The shipped bev_four_class.pt predates it
# (192 x 192 at 5 px/m, the older wider network); fine-tuning it on this recipe is still to do.
#   build/sumodrive train-perception --model bev --config experiments/configs/perception_bev_four_class.yaml --data runs/dataset --out runs/bev_four_class
#   build/sumodrive eval-perception --model bev --ckpt runs/bev_four_class/best.pt --data runs/dataset
# Keys: experiments/configs/README.md ("train-perception"). The camera rig comes from the dataset.
model_type: bev
model:
  classes: [road, lane, vehicle, pedestrian]
  bev_size: 96              # px, as perception_bev.yaml (the static model it starts from)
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
  pos_weight: [1.0, 8.0, 5.0, 15.0]  # paper: lane 8, vehicle 5, pedestrian 15
  threshold: 0.5
  augment: true
  calibrate: true          # per-class thresholds for the best IoU on training frames, before each validation
train:
  batch_size: 8
  lr: 1.0e-3                # 1-cycle peak
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 400           # a fine-tuning of the static model (train.init_from), sized for this 2-core machine
  init_from: ../models/bev_static.pt  # every tensor but the head; "" = from scratch (then use ~1500 steps)
  frame_stride: 2
  eval_every_steps: 200
  eval_frames: 200
  checkpoint_every_s: 300
  threads: 2
  seed: 0
