# 2D Rayleigh-Taylor instability: a heavy fluid (rho 3, the second) over a light one (rho 1) in a
# walled box [0, 1] x [0, 2] (free-slip sides, no-slip floor and lid), Atwood number 0.5, g = 1,
# nu = 0.002 both, no surface tension; the interface flat at y = 1, moving at 0.005 cos(2 pi x) in
# the inviscid linear mode at t = 0.
# The report's error.rayleigh_taylor fits the perturbation's growth rate while k a < 0.5 against
# linear theory, sqrt(A g k + nu^2 k^4) - nu k^2 = 1.6952, and gives the spike's and the bubble's
# tips at the end.
# Run: isph drivers/scenes/rayleigh_taylor_2d.yaml [--set resolution=32]
isph:
  scene: rayleigh_taylor_2d
  resolution: 64
  fluid:
    density: 1.0
    viscosity: 0.002
  perturbation:
    velocity: 0.005
  multiphase:
    gravity: 1.0
    second:
      density: 3.0
      viscosity: 0.002
    surface_tension:
      model: csf
      coefficient: 0.0
  time:
    end: 2.5
    dt: 0.005
