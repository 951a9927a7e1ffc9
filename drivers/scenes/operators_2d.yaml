# The corrected SPH operators on a perturbed lattice in the unit periodic box (lengths in box
# units): neighbour search, correction tensors, gradient/divergence/Laplacian, their errors on
# f = sin(2 pi x) sin(2 pi y) and their cost. Run: isph drivers/scenes/operators_2d.yaml
isph:
  scene: operators
  dimension: 2
  resolution: 256        # particles per side
  perturbation: 0.25     # lattice perturbation, spacings
  repeats: 3
  kernel:
    name: wendland_c2
    h_over_dx: 1.5
  neighbors:
    skin: 0.0            # spacings
