#!/bin/bash
# Sharded evaluation: every route x seed of a config dealt to the job's ranks (docs/cluster.md).
# Submit from the shared folder holding the sumodrive checkout:  sbatch scripts/slurm/batch.sbatch
#SBATCH --job-name=sumodrive-batch
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=8          # one rank per core: each rank runs one episode (SUMO) at a time
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=%x-%j.log
set -euo pipefail
CONFIG=${CONFIG:-experiments/configs/town01_dense.yaml}
OUT=${OUT:-runs/$(basename "$CONFIG" .yaml)}   # on rank 0's node (a shared folder is simplest)
SEEDS=${SEEDS:-0,1,2}
# --resume: a job that was cancelled or lost a node continues where it stopped, with any N.
# --kill-on-bad-exit=1: a rank that dies ends the step (Slurm would otherwise leave the others running).
srun --mpi=pmix --kill-on-bad-exit=1 build/sumodrive batch --quiet --resume --config "$CONFIG" --out "$OUT" --seeds "$SEEDS"
