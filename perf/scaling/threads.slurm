#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# MPI+X on one node with an OpenMP build of isph (ci/build-trilinos-openmp): ranks x threads
# splits of the same cores, same particles per core. Submit: sbatch perf/scaling/threads.slurm
#SBATCH --job-name=isph-threads
#SBATCH --nodes=1
#SBATCH --exclusive
#SBATCH --time=01:00:00
#SBATCH --output=isph-threads-%j.out
set -euo pipefail
cores=${SLURM_CPUS_ON_NODE:-32}
for threads in 1 2 4 8; do
  ranks=$((cores / threads))
  export OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads
  srun --ntasks=$ranks --cpus-per-task=$threads --cpu-bind=cores build-omp-trilinos/drivers/isph drivers/scenes/bench_3d.yaml \
    --set benchmark.particles_per_rank=$((30000 * threads)) --output results/threads-${ranks}x${threads}
done
