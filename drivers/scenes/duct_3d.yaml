# Start-up flow in a square duct, walls at x = 0, W and y = 0, W, periodic along z, driven by a
# body force F along z (nondimensional: W = 1, nu = 1, F = 8). Reference: the double series
# solution; relative L2 error at t_end / 2^k in error.history. Exercises 3D walls and their corners.
isph:
  scene: duct_3d
  resolution: 16         # particles across the duct
  duct:
    width: 1.0
    length: 0.5          # periodic length, in widths
  fluid:
    viscosity: 1.0
  flow:
    body_force: 8.0
  time:
    end: 0.5
    cfl: 0.25
