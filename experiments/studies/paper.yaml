# The paper's study on SUMO (issue 16; ../shared/SPEC.md "The paper's results"): every row of the
# paper's tables trained with one recipe, ../configs/ppo_cpu.yaml, over 3 training seeds
# (ppo.seed 0, 1, 2), each trained agent scored with `batch` on the test routes of town01,
# town02 and town03 over 3 episode seeds (0, 1, 2) with the demo's traffic (60 vehicles, 60
# pedestrians). study.md's table: per seed the mean over the three towns' episodes, then the
# mean ± std over the seeds, the paper's numbers beside them; table_driving_score.png and
# learning_curves.png. 99 cells and 30 trainings of one hour each: more than a day on 2 cores;
# run it in the background and resume it.
#   build/sumodrive study --config experiments/studies/paper.yaml --out runs/paper --jobs 2 [--resume] [--only CELL]
# Cells that differ only in score_set:/score_axes: (the towns) share one training:
# OUT/trainings/<row>__seed=<s>__<hash>/, run once, resumed never half-way (a killed training
# is redone from scratch). The `swap` row trains nothing: it scores the expert's seed-s
# checkpoint with the predicted road and lane swapped in (no fine-tuning, as the paper does).
#
# Deviations from ROACH (CARLA) and the paper, by design or by necessity:
#  - the recipe is ppo_cpu.yaml, not ROACH's (its header lists each change): a 96x96 BEV at
#    2.5 px/m, 6 envs x 384 steps on the three towns (worker i in towns[i mod 3]), 1 epoch,
#    constant lr 2e-4, Beta(2,2) start, an imitation term on the autopilot's labels, target_kl
#    0.03, 10-70 vehicles/pedestrians, one hour (time_budget 3600 s) per training instead of
#    10 M steps, no evaluation while training (the last checkpoint is scored);
#    the `pure_ppo` grids also train the expert, heatmap and predicted-route rows without the
#    imitation term (imitation_coef 0; one seed each, same budget), because the autopilot's labels
#    may teach exactly what the heatmap and predicted-route rows lack;
#  - SUMO towns (town01-03 of networks/) and their test routes, not CARLA's towns and routes;
#    SUMO's traffic (60/60, the demo's) instead of CARLA's busy-traffic benchmark; no weather;
#  - the learned sources are sumodrive's predictors (experiments/models/: bev_static.pt,
#    bev_four_class.pt, route.pt, stop.pt) on the OSMesa cameras (front, left, right 320x160),
#    not the paper's, at the policy's BEV geometry (96x96 at 2.5 px/m): bev_static.pt and
#    route.pt are trained at it, bev_four_class.pt (192 px) is resampled (nearest pixel);
#  - the four-class row replaces the object channels (vehicles, pedestrians) by the four-class
#    BEV model's, road and lane stay privileged (the model's road/lane are worse than the static
#    model's; the paper's finding is about the objects);
#  - scores are fractions; the paper's RC above 1 is as printed in the paper.
name: paper
base: ../configs/ppo_cpu.yaml
axes:
  ppo.seed: [0, 1, 2]  # training seeds: the training and the scoring configs
score_set:  # the scoring batches only (the trainings keep ppo_cpu.yaml's training scenario)
  scenario: {routes: test}  # replaces the training scenario (random routes) of ppo_cpu.yaml
  traffic.vehicles: 60
  traffic.pedestrians: 60
  traffic.signal_mode: sumo  # as demo.yaml, town02.yaml, town03.yaml
score_axes:
  scenario.network: [town01, town02, town03]
seeds: [0, 1, 2]  # episode seeds of every scoring batch
agents:
  - {name: expert, train: ../configs/ppo_cpu.yaml}
  - {name: no_static, train: ../configs/ppo_cpu.yaml, observation: {road: off, lane: off}}
  - {name: route_heatmap, train: ../configs/ppo_cpu.yaml, observation: {route: heatmap}}
  - {name: stop_gt_binary, train: ../configs/ppo_cpu.yaml, observation: {stop_zone: gt_binary}}
  - {name: stop_measurement_binary, train: ../configs/ppo_cpu.yaml, observation: {stop_zone: measurement_binary}}
grids:
  - name: swap  # the expert's checkpoints, predicted static swapped in: the cameras for scoring only
    axes: {ppo.seed: [0, 1, 2]}
    score_set: {cameras.enabled: true}
    score_axes: {scenario.network: [town01, town02, town03]}
    agents:
      - {name: predicted_static_swap, from: expert, observation: {road: predicted, lane: predicted}}
  - name: cameras  # rows trained with a learned source in the loop (cameras on while training)
    set: {cameras.enabled: true}
    axes: {ppo.seed: [0, 1, 2]}
    score_axes: {scenario.network: [town01, town02, town03]}
    agents:
      - {name: predicted_static, train: ../configs/ppo_cpu.yaml, observation: {road: predicted, lane: predicted}}
      - {name: route_predicted, train: ../configs/ppo_cpu.yaml, observation: {route: predicted}}
      - {name: stop_predicted_binary, train: ../configs/ppo_cpu.yaml, observation: {stop_zone: predicted_binary}}
      - name: four_class_objects
        train: ../configs/ppo_cpu.yaml
        observation: {vehicles: predicted, pedestrians: predicted, models: {bev: ../models/bev_four_class.pt}}
  - name: pure_ppo  # without the imitation term, one seed, same budget
    set: {ppo.imitation_coef: 0.0}
    axes: {ppo.seed: [0]}
    score_axes: {scenario.network: [town01, town02, town03]}
    agents:
      - {name: expert_pure_ppo, train: ../configs/ppo_cpu.yaml}
      - {name: route_heatmap_pure_ppo, train: ../configs/ppo_cpu.yaml, observation: {route: heatmap}}
  - name: pure_ppo_cameras
    set: {ppo.imitation_coef: 0.0, cameras.enabled: true}
    axes: {ppo.seed: [0]}
    score_axes: {scenario.network: [town01, town02, town03]}
    agents:
      - {name: route_predicted_pure_ppo, train: ../configs/ppo_cpu.yaml, observation: {route: predicted}}
table: {rows: agent, mean_over: [scenario.network], std_over: [ppo.seed]}
paper:  # SPEC.md "The paper's results" (CARLA): DS, RC, IS as fractions, mean ± std over 3 seeds
  expert: {driving_score: "0.778 ± 0.192", route_completion: "0.927 ± 0.159", infraction_score: "0.785 ± 0.089"}
  predicted_static_swap: {driving_score: "0.729 ± 0.196", route_completion: "0.844 ± 0.228", infraction_score: "0.813 ± 0.011"}
  no_static: {driving_score: "0.868 ± 0.119", route_completion: "1.109 ± 0.126", infraction_score: "0.768 ± 0.070"}
  route_heatmap: {driving_score: "0.018 ± 0.012", route_completion: "0.027 ± 0.011", infraction_score: "0.858 ± 0.041"}
  route_predicted: {driving_score: 0.484, route_completion: 0.574, infraction_score: 0.883}
  stop_gt_binary: {driving_score: "0.747 ± 0.073", route_completion: "0.908 ± 0.034", infraction_score: "0.791 ± 0.069"}
  stop_predicted_binary: {driving_score: "0.659 ± 0.141", route_completion: "0.779 ± 0.093", infraction_score: "0.892 ± 0.071"}
  stop_measurement_binary: {driving_score: "< 0.05"}
