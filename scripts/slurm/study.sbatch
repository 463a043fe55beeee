#!/bin/bash
# A distributed study: the cells of a study file dealt to the job's ranks, one rank per node,
# each running its cells --jobs at a time (docs/cluster.md). OUT must be on the shared file
# system (every rank writes its cells there; rank 0 alone writes study.json / study.md).
# Resubmitting the same script resumes (finished cells are kept), with any node count.
#SBATCH --job-name=sumodrive-study
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16           # the rank's cells run --jobs at a time, one SUMO each
#SBATCH --time=12:00:00
#SBATCH --signal=TERM@120            # SIGTERM before the limit: running cells stop, study.json records them
#SBATCH --output=%x-%j.log
set -euo pipefail
STUDY=${STUDY:-experiments/studies/traffic_lights.yaml}
OUT=${OUT:-runs/$(basename "$STUDY" .yaml)}   # on the shared file system
RESUME=""
[ -f "$OUT/study.json" ] && RESUME=--resume
# --kill-on-bad-exit=1: a rank that dies ends the step; rank 0 records what was running.
srun --mpi=pmix --kill-on-bad-exit=1 build/sumodrive study --config "$STUDY" --out "$OUT" \
    --jobs "$SLURM_CPUS_PER_TASK" $RESUME
