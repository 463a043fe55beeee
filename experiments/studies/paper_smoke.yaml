# Smoke version of experiments/studies/paper.yaml: two rows, two training seeds, two towns, one
# episode seed, tiny trainings (paper_smoke_train.yaml) and one short random route per town, so
# the whole study takes well under a minute on 2 cores. tests/experiments/study_runner_test.cpp
# runs it: once uninterrupted, and once killed with kill -9 mid-run and resumed with --resume,
# whose study.json must equal the uninterrupted one (timing aside).
#   build/sumodrive study --config experiments/studies/paper_smoke.yaml --out runs/paper_smoke --jobs 2
# Rows: `expert` trains once per ppo.seed (2 trainings in OUT/trainings/); `expert_stop_binary`
# scores the expert's seed-s checkpoint with the stop-zone planes swapped for gt_binary (same
# shape), without training: its cells share the expert's trainings.
name: paper_smoke
base: paper_smoke_train.yaml
axes:
  ppo.seed: [0, 1]  # training seeds: in the training and the scoring configs
score_set:  # scoring batches only: the training configs stay those of paper_smoke_train.yaml
  scenario: {random_routes: {count: 1, min_length: 100, max_length: 250, seed: 5}}
  traffic.vehicles: 0  # an empty town: the smoke tests the study's mechanics, not the driving
  traffic.pedestrians: 0
score_axes:
  scenario.network: [town01, town02]
seeds: [0]
agents:
  - {name: expert, train: paper_smoke_train.yaml}
  - {name: expert_stop_binary, from: expert, observation: {stop_zone: gt_binary}}
table: {rows: agent, mean_over: [scenario.network], std_over: [ppo.seed]}
paper:
  expert: {driving_score: "0.778 ± 0.192", route_completion: "0.927 ± 0.159", infraction_score: "0.785 ± 0.089"}
  expert_stop_binary: {driving_score: "0.747 ± 0.073", route_completion: "0.908 ± 0.034", infraction_score: "0.791 ± 0.069"}
