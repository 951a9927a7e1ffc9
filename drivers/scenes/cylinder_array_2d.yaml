# Stokes flow through a periodic square array of cylinders (one cylinder in the unit cell), driven
# by a body force g along x. Reference: Sangani & Acrivos (1982), drag per unit length F/(mu U)
# against the solid fraction c (error.drag). The run marches to the steady state (backward Euler);
# particles stay on their lattice (Stokes flow has no advection term).
isph:
  scene: cylinder_array_2d
  resolution: 80         # particles along the cell side
  cylinder:
    solid_fraction: 0.1  # 0.05, 0.1, 0.2, 0.3, 0.4, 0.5 have reference values
  flow:
    body_force: 1.0
  fluid:
    viscosity: 1.0
  particles:
    move: false
  time:
    end: 1.0
    dt: 0.01
    theta: 1.0
