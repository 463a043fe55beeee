# Perception measured online (issue 16 item 2, the paper's "offline IoU does not carry over"):
# the frames an agent visits when it drives the three towns' TEST routes at the demo's 60/60
# traffic, with the GT planes of the same ticks, for eval-perception. Weather as in the
# training dataset (collect.yaml), so only the driver differs from the offline validation.
#   build/sumodrive collect --config experiments/configs/collect_online.yaml --agent ppo:CKPT --frames 3000 --out runs/online_ppo
#   build/sumodrive eval-perception --model bev --ckpt experiments/models/bev_static.pt --data runs/online_ppo --split all
# (scripts/online_offline_perception runs both for several drivers and writes the table.)
# With --agent ppo:CKPT the env's BEV takes the checkpoint's geometry (96 x 96 at 2.5 px/m for
# the CPU expert), which is the 96 px static BEV and route models' own; without it (the
# autopilot, unperturbed here) it is this file's `bev:`.
routes: test
bev: {size: 96, pixels_per_meter: 2.5}
traffic:
  signal_mode: sumo
cameras:
  detail: medium
  lights: far_side  # as collect.yaml: the stop classifier was trained on far-side heads
weather:
  speed: 1.0
collect:
  towns: [town01, town02, town03]
  vehicles: [60, 60]
  pedestrians: [60, 60]
  weather_presets: [ClearNoon, CloudyNoon, WetNoon, WetCloudyNoon, SoftRainNoon, MidRainyNoon, HardRainNoon,
                    ClearSunset, CloudySunset, WetSunset, SoftRainSunset, ClearNight, CloudyNight, WetNight,
                    FoggyNoon, DustyDusk]
  validation_every: 0        # every frame is evaluated (--split all)
  max_episode_seconds: 180
  jpeg_quality: 90
  bev_deflate: 4
  frames: 3000
  seed: 0
  perturbation:
    enabled: false           # the driver's own actions
