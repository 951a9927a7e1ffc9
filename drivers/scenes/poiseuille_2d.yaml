# Start-up Poiseuille flow between no-slip plates y = 0 and y = H, driven by a body force F along
# the periodic x direction, from rest (nondimensional: H = 1, nu = 1, F = 8, so u_max = 1).
# Reference: the series solution (REFERENCES.md section 4); the report gives the relative L2
# velocity error at t_end / 2^k, k = 5 ... 0 (error.history), from the start to steady state.
# Run: isph drivers/scenes/poiseuille_2d.yaml [--set resolution=80]
isph:
  scene: poiseuille_2d
  resolution: 40         # particles across the channel
  channel:
    width: 1.0           # H
    length: 0.5          # periodic length, in widths
  fluid:
    viscosity: 1.0
  flow:
    body_force: 8.0
  time:
    end: 1.0             # about 10 decay times of the slowest mode (H^2 / (pi^2 nu))
    cfl: 0.25
  walls:
    distance: normals    # or holmes (one-sided kernel sums)
