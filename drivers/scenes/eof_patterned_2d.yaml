# Ajdari's inhomogeneous electro-osmosis: a slit between plates y = 0 and H whose zeta potential
# varies along the walls as zeta_0 cos(2 pi x / wavelength) (both walls in phase), in a field E
# along x. The double layers slip at the local Helmholtz-Smoluchowski velocity -eps zeta(x) E / mu,
# which changes sign along the wall: recirculating cells and no net flow. Nondimensional: H = 1,
# nu = rho = eps = 1, zeta_0 = -1 thermal voltage, E = 0.01 (Re = 0.01: Stokes flow), kappa H = 50.
# Reference: the thin-layer Stokes solution (README, "Electrokinetics", the derivation).
# Run: isph drivers/scenes/eof_patterned_2d.yaml [--set resolution=200 --set electrokinetics.debye_length=0.01]
isph:
  scene: eof_patterned_2d
  resolution: 100        # particles across: 2 per Debye length
  channel:
    width: 1.0
    length: 2.0          # in widths: one wavelength
  particles:
    move: fixed          # Stokes cells: the Eulerian form, the layers solved once
  time:
    end: 1.5
    dt: 0.05
    theta: 1.0           # backward Euler to the steady state
  electrokinetics:
    model: debye_huckel
    debye_length: 0.02
    zeta:
      lower: 0.0         # the base; the pattern's amplitude below
      upper: 0.0
      pattern: cosine
      amplitude: -1.0
      wavelength: 2.0
    field:
      x: 0.01
