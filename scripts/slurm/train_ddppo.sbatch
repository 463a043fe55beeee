#!/bin/bash
# DD-PPO training: one rank per node, each with ppo.n_envs env workers and a learner replica;
# gradients all-reduced every minibatch (docs/cluster.md). Resubmitting the same script resumes
# from OUT/last.pt, with the same or another node count.
#SBATCH --job-name=sumodrive-ddppo
#SBATCH --nodes=8
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=8            # n_envs (6) workers + the learner's threads
#SBATCH --time=24:00:00
#SBATCH --signal=TERM@300            # SIGTERM to the ranks 5 min before the limit: the update ends, last.pt is saved
#SBATCH --output=%x-%j.log
set -euo pipefail
CONFIG=${CONFIG:-experiments/configs/ppo_paper.yaml}
OUT=${OUT:-runs/ddppo_paper}          # written by rank 0 only
RESUME=""
[ -f "$OUT/last.pt" ] && RESUME=--resume
# --kill-on-bad-exit=1: a rank that dies ends the step at once; without it the others would wait in
# the gradient all-reduce until the time limit. last.pt stays intact; resubmit to resume.
srun --mpi=pmix --kill-on-bad-exit=1 build/sumodrive train --config "$CONFIG" --out "$OUT" $RESUME
