# Second stage of the shipped stop classifier: perception_stop.yaml's best.pt trained 300 more
# steps at a lower 1-cycle peak (this machine's budget stopped the first stage at 600 steps).
#   build/sumodrive train-perception --model stop --config experiments/configs/perception_stop_finetune.yaml --data runs/dataset --out runs/stop_finetune
model_type: stop
model:
  camera: front
  input_width: 224
  input_height: 112
  pos_weight: 3.0
  threshold: 0.4
train:
  batch_size: 16
  lr: 3.0e-4
  schedule: onecycle
  pct_start: 0.1
  weight_decay: 1.0e-4
  max_steps: 300
  eval_every_steps: 150
  eval_frames: 600
  threads: 2
  seed: 1
  init_from: ../../runs/stop/best.pt
