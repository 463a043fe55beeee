# The autopilot on every test route of town02.
scenario:
  network: town02
  routes: test
traffic:
  vehicles: 60
  pedestrians: 60
seeds: [0]
