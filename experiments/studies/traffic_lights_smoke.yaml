# Smoke study of `sumodrive study`: 2 x 2 cells (cycle scale x yellow scale of the net's
# programmes, SUMO's static programme scaled) with the autopilot on the two short routes of
# experiments/configs/smoke.yaml. Under a minute on 2 cores with --jobs 2.
#   build/sumodrive study --config experiments/studies/traffic_lights_smoke.yaml --out runs/tl_smoke --jobs 2
name: traffic_lights_smoke
base: ../configs/smoke.yaml
set:
  traffic.signal_mode: scaled  # cycle_scale and yellow_scale act in this mode
axes:
  traffic.cycle_scale: [1.0, 0.5]
  traffic.yellow_scale: [1.0, 0.5]
agents:
  - autopilot
seeds: [0]
heatmap: {x: traffic.yellow_scale, y: traffic.cycle_scale, metric: driving_score}
plots:
  - {x: traffic.yellow_scale, metric: route_completion}
