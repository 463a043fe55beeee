# Stop-zone classifier (paper: EfficientNet-B0 on the front camera, "is the ego affected by a red
# light", BCE with a positive weight, threshold 0.4 at run time). From scratch: no pretrained
# weights exist here.
#   build/sumodrive train-perception --model stop --data runs/dataset --out runs/stop
#   build/sumodrive eval-perception --model stop --ckpt runs/stop/best.pt --data runs/dataset
model_type: stop
model:
  camera: front
  input_width: 224          # px: the front image downscaled (0.7) for speed
  input_height: 112
  width_multiplier: 1.0     # EfficientNet-B0
  depth_multiplier: 1.0
  dropout: 0.2
  pos_weight: 3.0           # ~21 % of the frames are positive
  threshold: 0.4
  augment: true
train:
  batch_size: 16
  lr: 1.0e-3                # 1-cycle peak (the paper: Adam 1e-4 for 10 epochs, far beyond this machine's budget)
  schedule: onecycle
  weight_decay: 1.0e-4
  max_steps: 600            # ~9,600 frames, sized for this 2-core machine
  eval_every_steps: 200
  eval_frames: 600
  threads: 2
  seed: 0
