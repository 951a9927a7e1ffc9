# Electrokinetic mixing (the method's showcase, as a periodic analogue of the mixing channel):
# walls made of alternating zeta patches (+1 and -1 thermal voltage, wavelength 1), the upper
# wall's opposite the lower's, in a field E along x. The patches' slip drives counter-rotating
# cells that span the channel and stir two streams of a passive species (c = 0 below, 1 above,
# diffusivity D: Peclet U H / D = 100). Nondimensional: H = 1, nu = rho = eps = 1, E = 1 (slip 1),
# kappa H = 20. Fixed particles (the species' advection in its rows). Reported: the mixing index
# 1 - sigma(c) / sigma(c_0) against time (species.history); perf/mixing_study.py varies E.
# Run: isph drivers/scenes/mixing_channel_2d.yaml [--set electrokinetics.field.x=2] [--output DIR --set output.every=40]
isph:
  scene: mixing_channel_2d
  resolution: 40         # particles across: 2 per Debye length
  channel:
    width: 1.0
    length: 2.0          # two wavelengths
  particles:
    move: fixed
  time:
    end: 4.0
    cfl: 0.5
  electrokinetics:
    model: nonlinear
    debye_length: 0.05
    zeta:
      pattern: square
      amplitude: -1.0
      wavelength: 1.0
      upper_shift: 0.5   # the upper wall's patches opposite the lower's
    field:
      x: 1.0
  species:
    diffusivity: 0.01
