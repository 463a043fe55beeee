# The traffic-light ablation study, in three grids (one study.json / study.md):
#   - the top level: programme type x yellow scale x convention, on town01 and town03, for the
#     autopilot, the PPO expert, and the expert with the stop-zone planes swapped for their
#     binary form (gt_binary: the planes all on while "affected by a red light");
#   - cycle: SUMO's static programme with its cycle scaled (0.5 to 2), both towns, the autopilot
#     and the expert (DS, red-light runs and the background's time loss against cycle scale);
#   - cameras: head placement (cameras.lights near_side | far_side) x both towns for the expert
#     with the camera-based stop classifier (stop_zone: predicted_binary, experiments/models/stop.pt,
#     front camera only); cameras cost an episode ~8x, so this grid is 4 cells of two routes.
# Three seeds, three test routes per town (the cameras grid: two)
# (experiments/configs/traffic_lights.yaml).
#   build/sumodrive study --config experiments/studies/traffic_lights.yaml --out runs/tl --jobs 2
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
grids:
  - name: cycle
    set: {traffic.signal_mode: static}
    axes:
      scenario.network: [town01, town03]
      traffic.cycle_scale: [0.5, 1.0, 1.5, 2.0]
    agents:
      - autopilot
      - {name: expert, agent: "ppo:../models/agent_ppo.pt"}
  - name: cameras
    set:
      traffic.signal_mode: static
      scenario.route_limit: 2  # the expert with the classifier stands at the third town01 route until the timeout
      cameras.enabled: true
      cameras.rig.front: {x: 1.0, y: 0.0, z: 1.7, yaw_deg: 0, pitch_deg: 0, fov_deg: 100, width: 320, height: 160}
    axes:
      scenario.network: [town01, town03]
      cameras.lights: [near_side, far_side]
    agents:
      - {name: expert_stop_predicted, agent: "ppo:../models/agent_ppo.pt", observation: {stop_zone: predicted_binary}}
heatmap: {x: traffic.yellow_scale, y: traffic.signal_mode, metric: signals.red_runs_per_km}
plots:
  - {x: traffic.yellow_scale, metric: driving_score}
  - {x: traffic.yellow_scale, metric: signals.dilemma_events}
  - {x: traffic.cycle_scale, metric: driving_score}
  - {x: traffic.cycle_scale, metric: signals.traffic_time_loss_s}
