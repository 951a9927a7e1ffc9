# A channel between no-slip plates y = 0 and y = H with open ends: an inflow at x = 0 with a
# prescribed velocity (the developed Poiseuille profile of mean U, or a plug) and an outflow at
# x = L held at p = 0 (nondimensional: H = 1, U = 1, nu = 1, so Re = 1), started from rest.
# Reference (developed inflow): steady Poiseuille flow, u = 6 U y (H - y) / H^2 and the linear
# pressure p = 12 rho nu U (L - x) / H^2. The outflow fixes the pressure: the Poisson system is
# regular (no pinned row). Particles stay on their lattice (open boundaries create none).
# Run: isph drivers/scenes/open_channel_2d.yaml [--set resolution=40]
isph:
  scene: open_channel_2d
  resolution: 20         # particles across the channel
  channel:
    width: 1.0           # H
    length: 2.0          # L, in widths
  fluid:
    viscosity: 1.0
  flow:
    mean_velocity: 1.0
  inflow:
    profile: developed   # or plug
  time:
    end: 1.0             # about 10 decay times of the slowest mode (H^2 / (pi^2 nu))
    cfl: 1.0
