# The main job: the autopilot on every test route of town01 with busy traffic.
#   build/sumodrive batch --config experiments/configs/demo.yaml --out runs/demo
scenario:
  network: town01
  routes: test
traffic:
  vehicles: 60
  pedestrians: 60
  signal_mode: sumo
seeds: [0]
expect:
  driving_score: {min: 0.8}
