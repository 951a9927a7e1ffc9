# Electro-osmotic flow in a slit between plates y = 0 and y = H of zeta potential zeta, driven by
# a field E along the periodic x direction, from rest. The walls' double layers come from the
# Poisson-Boltzmann equation (Newton; here linearised: Debye-Hueckel), the field's force on
# their charge drives the flow (nondimensional: H = 1, nu = rho = eps = 1, zeta = -1 thermal
# voltage, E = 1, so the Helmholtz-Smoluchowski velocity -eps zeta E / mu is 1; kappa H = 10).
# Reference: the steady profile u = U_eo (1 - psi/zeta) (+ F y (H - y) / (2 nu) with a body force).
# Run: isph drivers/scenes/eof_channel_2d.yaml [--set flow.body_force=8 --set electrokinetics.debye_length=0.02]
isph:
  scene: eof_channel_2d
  resolution: 40         # particles across: 4 per Debye length
  channel:
    width: 1.0
    length: 0.5          # in widths
  fluid:
    viscosity: 1.0
  flow:
    body_force: 0.0      # a pressure-driven part
  time:
    end: 1.5             # 15 decay times H^2 / (pi^2 nu): steady
    cfl: 0.25
  electrokinetics:
    model: debye_huckel  # or nonlinear (sinh)
    debye_length: 0.1
    zeta:
      lower: -1.0
      upper: -1.0
    field:
      x: 1.0
