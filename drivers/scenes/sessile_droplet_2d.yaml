# 2D sessile droplet: the second fluid on the floor of a box periodic along x (1.5 x 0.625, a lid
# at the top), rho = 1 and nu = 0.2 both, sigma = 1, no gravity. The droplet has the area of a half
# disc of R = 0.25 and starts as the circular cap of droplet.initial_angle (90: the half disc); it
# relaxes to the cap of the contact angle the walls prescribe (walls.contact_angle, through the
# droplet). The report's error.contact_angle fits a circle to the interface above the wall's band
# and gives the angle it meets the floor at, and its radius against sqrt(A / (theta - sin theta cos theta)).
# Measured (README "Two fluids"): 120 from 90: 121.5 at t = 3; 60 from 45: 59.6 at t = 1.5; 60 from
# 90 (spreading): 63.4 at t = 1.5, 63.2 at t = 6 (the contact line stops short when it advances).
# Run: isph drivers/scenes/sessile_droplet_2d.yaml [--set walls.contact_angle=120]
isph:
  scene: sessile_droplet_2d
  resolution: 64
  fluid:
    density: 1.0
    viscosity: 0.2
  droplet:
    radius: 0.25
    initial_angle: 90.0
  walls:
    contact_angle: 60.0
  multiphase:
    second:
      density: 1.0
      viscosity: 0.2
    surface_tension:
      model: csf
      coefficient: 1.0
  time:
    end: 1.5
    dt: 0.0008           # the explicit capillary limit sqrt(rho dx^3 / (2 pi sigma)) at 64 per unit length (droplet_2d is stable to 3x it)
