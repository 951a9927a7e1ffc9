# 2D oscillating droplet (the issue's benchmark): R = 0.25 in the unit periodic box, released at
# rest from r = R (1 + 0.05 cos 2 theta), sigma = 1, rho = 1 both, nu = 0.01 both (Ohnesorge
# number mu / sqrt(rho sigma 2R) = 0.014). Lamb's inviscid mode-2 period
# 2 pi / sqrt(6 sigma / ((rho1 + rho2) R^3)) = 0.4534; two periods. Measured (README "Two
# fluids"): 0.4999 at 64 across (+10%); nu = 0.005 gives +4% but the run goes unstable near t = 0.8.
# Run: isph drivers/scenes/oscillating_droplet_2d.yaml [--set resolution=32 --set time.dt=0.0011]
isph:
  scene: oscillating_droplet_2d
  resolution: 64
  fluid:
    density: 1.0
    viscosity: 0.01
  droplet:
    radius: 0.25
    amplitude: 0.05
  multiphase:
    second:
      density: 1.0
      viscosity: 0.01
    surface_tension:
      model: csf
      coefficient: 1.0
  time:
    end: 1.0
    dt: 0.0004           # half the explicit capillary limit at 64 across
