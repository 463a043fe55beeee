# The autopilot on a real city with a SUMO scenario as the background (issue 18, item 7):
# real_bologna_scenario/bologna.sumocfg runs randomTrips demand (a car every 2.5 s, a pedestrian every 3 s, from
# SUMO's clock 0, so the streets fill during the first minute) on the net of
# ../shared/real-networks/ beside the checkout (see README, "Real cities"; without it the config
# exits 2 naming the path it looked for). Our own spawner is off (no traffic.vehicles). The same
# 12 random routes as real_bologna.yaml, seed 0.
scenario:
  sumocfg: real_bologna_scenario/bologna.sumocfg
  random_routes: {count: 12, min_length: 300, max_length: 1500, seed: 5}
seeds: [0]
