# The autopilot on every test route of town03 in ROACH's traffic (150 vehicles, 200
# pedestrians, inside ROACH's training ranges of 100-160 and 120-300).
#   build/sumodrive batch --config experiments/configs/town03_dense.yaml --seeds 0,1,2
scenario:
  network: town03
  routes: test
traffic:
  vehicles: 150
  pedestrians: 200
seeds: [0, 1, 2]
expect:
  driving_score: {min: 0.9}
