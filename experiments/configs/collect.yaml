# The driving dataset of the paper's three predictors (BEV segmentation, desired route, stop
# zone): the autopilot on random train routes of every town at 10 Hz, its actions perturbed
# (triangular offsets, Codevilla et al.), traffic drawn per episode, the weather starting
# from a random preset and drifting while it drives, one episode in ten held out.
#   build/sumodrive collect --out runs/dataset --hours 1 [--resume]
#   build/sumodrive dataset-info runs/dataset
# Format: docs/dataset.md.
routes: train  # of each town's routes.yaml (the test routes stay unseen)
traffic:
  signal_mode: sumo
cameras:
  detail: medium
  # The stop classifier (a later issue) sees the front camera only. With heads at the stop line
  # (near_side) they fall above its field of view once the ego waits at the line; across the
  # junction (far_side) the red head stays in view while the ego is stopped for it.
  lights: far_side
weather:
  speed: 1.0  # drift rate of weather.dynamic (1 = about one storm cycle per 10 min)
collect:
  towns: [town01, town02, town03]  # episode e drives in town e mod 3
  vehicles: [20, 100]              # background vehicles, drawn per episode (ROACH-like density for these towns)
  pedestrians: [20, 120]
  weather_presets: [ClearNoon, CloudyNoon, WetNoon, WetCloudyNoon, SoftRainNoon, MidRainyNoon, HardRainNoon,
                    ClearSunset, CloudySunset, WetSunset, SoftRainSunset, ClearNight, CloudyNight, WetNight,
                    FoggyNoon, DustyDusk]
  validation_every: 10       # one episode of each ten, chosen by the seed, is validation
  max_episode_seconds: 180   # s; an episode also ends on route completion or a training termination
  jpeg_quality: 90
  bev_deflate: 4
  frames: 36000              # default size: one hour of driving at 10 Hz
  seed: 0
  perturbation:
    enabled: true
    probability: 0.01        # per tick when idle: one about every 10 s
    steer_share: 0.7         # the rest perturb acc (throttle / brake)
    steer: [0.1, 0.4]        # |peak offset|
    acc: [0.3, 0.8]
    duration: [0.5, 2.0]     # s, ramp up then down
    cooldown: 3.0            # s left to the autopilot to recover
