# 2D static droplet (the issue's benchmark): R = 0.25 in the unit periodic box, sigma = 1,
# equal densities and viscosities (rho = 1, nu = 0.05: Laplace number sigma rho 2R / mu^2 = 200).
# The pressure jump is measured against Laplace's sigma / R = 4; the spurious currents are the
# report's capillary number max|u| mu / sigma.
# Run: isph drivers/scenes/droplet_2d.yaml [--set resolution=32]
isph:
  scene: droplet_2d
  resolution: 64
  fluid:
    density: 1.0
    viscosity: 0.05
  droplet:
    radius: 0.25
  multiphase:
    second:
      density: 1.0
      viscosity: 0.05
    surface_tension:
      model: csf
      coefficient: 1.0
  time:
    end: 0.1
    dt: 0.0004           # half the explicit capillary limit sqrt(rho dx^3 / (2 pi sigma)) at 64 across
