# The autopilot on every train route of town01, the demo's traffic.
scenario:
  network: town01
  routes: train
traffic:
  vehicles: 60
  pedestrians: 60
seeds: [0]
