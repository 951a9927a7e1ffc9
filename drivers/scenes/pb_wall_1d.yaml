# The electric double layer of one charged plane wall (y = 0) in a symmetric z:z electrolyte:
# the nonlinear Poisson-Boltzmann equation lap psi = kappa^2 sinh(psi), psi in thermal voltages
# k_B T / z e, solved by Newton's method (each step one GMRES + multigrid solve), against
# Gouy-Chapman psi = 4 artanh(tanh(zeta/4) exp(-kappa y)). The strip is periodic along the wall;
# its far side (a wall at psi = 0) is kappa H = 20 Debye lengths away.
# Run: isph drivers/scenes/pb_wall_1d.yaml [--set resolution=160 --set electrokinetics.zeta.lower=4]
isph:
  scene: pb_wall_1d
  resolution: 80         # particles across the height: 4 per Debye length
  strip:
    height: 1.0
    length: 0.25         # in heights
  electrokinetics:
    model: nonlinear     # or debye_huckel
    debye_length: 0.05
    zeta:
      lower: 1.0         # thermal voltages (25.7 mV for z = 1 at 25 C)
    newton:
      tolerance: 1.0e-10
      max_iterations: 20
