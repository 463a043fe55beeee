# The traffic-light ablation study: programme type x yellow scale x convention, on town01 and
# town03, for the autopilot, the PPO expert, and the expert with the stop-zone planes swapped
# for their binary form (gt_binary: the planes all on while "affected by a red light"). Three
# seeds, three test routes per town.
#   build/sumodrive study --config experiments/studies/traffic_lights.yaml --out runs/tl --jobs 2
# Head placement (cameras.lights) and the camera-based stop classifier are in
# traffic_lights_cameras.yaml: they need the cameras on, which costs every cell ~10x.
name: traffic_lights
base: ../configs/traffic_lights.yaml
axes:
  scenario.network: [town01, town03]
  traffic.signal_mode: [static, actuated, delay_based]
  traffic.yellow_scale: [0.5, 1.0]
  traffic.signal_convention: [eu, us]
agents:
  - autopilot
  - {name: expert, agent: "ppo:../models/agent_ppo.pt"}
  - {name: expert_stop_binary, agent: "ppo:../models/agent_ppo.pt", observation: {stop_zone: gt_binary}}
heatmap: {x: traffic.yellow_scale, y: traffic.signal_mode, metric: signals.red_runs_per_km}
plots:
  - {x: traffic.yellow_scale, metric: driving_score}
  - {x: traffic.yellow_scale, metric: signals.dilemma_events}
