# Benchmark mode: 3D periodic implicit ISPH (decaying ABC flow, A = B = C = 1, nu = 0.1) sized
# per rank, so the global problem grows with the rank count. Warm-up steps, then timed steps;
# the figure of merit is particle-steps per second over the timed steps (README, "Benchmark").
# Run: mpirun -np N isph drivers/scenes/bench_3d.yaml [--set benchmark.quick=true]
#
# Tuned for the step's cost (measured in README "Performance"): a skin of 2.5 spacings keeps the
# halo for five steps at CFL 0.25 (1.5: three; each rebuild builds the pressure's multigrid
# anew, and 2.5 brings that setup under a quarter of the solve); the pressure solve stops at a relative residual of 1e-8 (the
# velocity error is the same to four digits as at 1e-10). Its multigrid is built on the matrix
# without the entries weaker than 0.2 times their row's strongest off-diagonal, lumped onto the
# diagonal (preconditioner.filter: 25 of the ~105 entries per row are kept), and smooths with
# Chebyshev of degree 3: the hierarchy on all ~105 neighbours of a row cost 2.5-3x the setup
# (the products of a 105-entry matrix) and 0.3-0.5 kB more per particle; on the sparse one GMRES
# on the full matrix needs 10.6-10.8 iterations from 32k to 216k particles (14-16 before). The
# hierarchy is refreshed every second step and applied as it is in between (refresh_every 2:
# the same iterations, a third less setup between the rebuilds, which build it anew).
isph:
  scene: bench_3d
  fluid:
    viscosity: 0.1
  time:
    cfl: 0.25
  neighbors:
    skin: 2.5
  solver:
    poisson:
      preconditioner:
        filter: 0.2
        refresh_every: 2
      Belos:
        "Convergence Tolerance": 1.0e-8
      MueLu:
        "smoother: type": CHEBYSHEV
        "smoother: params":
          "chebyshev: degree": 3
  benchmark:
    particles_per_rank: 30000
    warmup_steps: 3
    timed_steps: 30
    min_timed_seconds: 60.0
    quick: false
