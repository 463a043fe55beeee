# Base config of the traffic-light study (experiments/studies/traffic_lights.yaml): the first
# three test routes of a town (the study sets the town), 60 vehicles, 60 pedestrians, with a
# tenth of the background running fresh reds, so the ego meets cars that run lights.
scenario:
  network: town01
  routes: test
  route_limit: 3
traffic:
  vehicles: 60
  pedestrians: 60
  red_light_runners: 0.1
seeds: [0, 1, 2]
