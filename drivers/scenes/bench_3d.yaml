# Benchmark mode: 3D periodic implicit ISPH (decaying ABC flow, A = B = C = 1, nu = 0.1) sized
# per rank, so the global problem grows with the rank count. Warm-up steps, then timed steps;
# the figure of merit is particle-steps per second over the timed steps (README, "Benchmark").
# Run: mpirun -np N isph drivers/scenes/bench_3d.yaml [--set benchmark.quick=true]
#
# Tuned for the step's cost (measured in README "Performance"): a skin of 1.5 spacings keeps the
# candidate list for three steps at CFL 0.25; the pressure solve stops at a relative residual of
# 1e-8 (the velocity error is the same to four digits as at 1e-10) and smooths with Chebyshev
# (more iterations than Gauss-Seidel, each a third of the cost). The first coarsening ("level
# 1") drops the entries with |a_ij| < 0.02 sqrt(a_ii a_jj) from the aggregation graph: with all
# of a row's ~105 neighbours in it, aggregates held ~150 rows (the second coarsening ~80), and
# the iterations grew with size (15.8 at 32k, 20.6 at 216k) and ranks; dropped, the first
# level coarsens ~27:1 and the iterations stay at 14-16 (README "Performance of the step").
isph:
  scene: bench_3d
  fluid:
    viscosity: 0.1
  time:
    cfl: 0.25
  neighbors:
    skin: 1.5
  solver:
    poisson:
      Belos:
        "Convergence Tolerance": 1.0e-8
      MueLu:
        "smoother: type": CHEBYSHEV
        "level 1":
          "aggregation: drop tol": 0.02
  benchmark:
    particles_per_rank: 30000
    warmup_steps: 3
    timed_steps: 30
    min_timed_seconds: 60.0
    quick: false
