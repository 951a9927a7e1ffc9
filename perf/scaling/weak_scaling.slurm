#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# Weak scaling of the isph benchmark on a Slurm cluster: one job per node count, fixed particles
# per rank. Edit the partition/account lines; submit with e.g.
#   for n in 1 2 4 8 16; do sbatch --nodes=$n perf/scaling/weak_scaling.slurm; done
#SBATCH --job-name=isph-weak
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=isph-weak-%j.out
##SBATCH --partition=...
##SBATCH --account=...
set -euo pipefail
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1} OMP_PROC_BIND=spread OMP_PLACES=threads
out=results/weak-${SLURM_JOB_NUM_NODES}n-${SLURM_NTASKS}r
srun --cpu-bind=cores build/drivers/isph drivers/scenes/bench_3d.yaml \
  --set benchmark.particles_per_rank=${ISPH_PER_RANK:-30000} --output "$out"
grep -A3 "fom:" "$out/report.yaml" | head -4; grep "result:" "$out/report.yaml" | tail -1
