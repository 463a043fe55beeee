# The autopilot on every test route of town03.
scenario:
  network: town03
  routes: test
traffic:
  vehicles: 60
  pedestrians: 60
seeds: [0]
