# Start-up Couette flow: the upper plate (y = H) moves at V0 along the periodic x direction from
# t = 0, the lower one is fixed (nondimensional: H = 1, nu = 1, V0 = 1). Reference: the series
# solution (REFERENCES.md section 4), relative L2 error at t_end / 2^k in error.history.
isph:
  scene: couette_2d
  resolution: 40
  channel:
    width: 1.0
    length: 0.5
  fluid:
    viscosity: 1.0
  flow:
    wall_velocity: 1.0   # V0
  time:
    end: 1.0
    cfl: 0.05            # the impulsive start: Crank-Nicolson needs small steps early (0.25: 13% error at t = 1/32)
