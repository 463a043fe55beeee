# The autopilot on a real city (issue 18's done-when table): 12 random routes of 300-1500 m
# (checked against the ego's geometry: no U-turns, car lanes only, lane changes that fit),
# 40 vehicles and 40 pedestrians, seeds 0-2. The net is not part of the repository: it is read
# from ../shared/real-networks/ beside the checkout (see README, "Real cities"); without it the
# config exits 2 naming the path it looked for.
scenario:
  network: ../../../shared/real-networks/bologna_acosta_peds/bologna_acosta_peds.net.xml
  random_routes: {count: 12, min_length: 300, max_length: 1500, seed: 5}
traffic:
  vehicles: 40
  pedestrians: 40
seeds: [0, 1, 2]
