# Benchmark mode: 3D periodic implicit ISPH (decaying ABC flow, A = B = C = 1, nu = 0.1) sized
# per rank, so the global problem grows with the rank count. Warm-up steps, then timed steps;
# the figure of merit is particle-steps per second over the timed steps (README, "Benchmark").
# Run: mpirun -np N isph drivers/scenes/bench_3d.yaml [--set benchmark.quick=true]
isph:
  scene: bench_3d
  fluid:
    viscosity: 0.1
  time:
    cfl: 0.25
  neighbors:
    skin: 0.5
  benchmark:
    particles_per_rank: 30000
    warmup_steps: 3
    timed_steps: 30
    min_timed_seconds: 60.0
    quick: false
