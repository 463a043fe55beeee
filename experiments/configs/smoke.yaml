# CI smoke scenario: two short town01 routes, under a minute.
scenario:
  network: town01
  routes: [town01_test_00, town01_test_01]
traffic:
  vehicles: 30
  pedestrians: 30
seeds: [0]
expect:
  driving_score: {min: 0.9}
