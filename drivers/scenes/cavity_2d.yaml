# Lid-driven cavity: the unit square, the lid y = 1 moving at U = 1, Reynolds number U L / nu.
# Reference: Ghia, Ghia & Shin (1982), u on the vertical centreline (error.ghia: the largest
# deviation over their 15 interior points). Other Reynolds numbers: --set reynolds=400 (or 1000;
# raise time.end and resolution with it).
# The particles stay on their lattice (Eulerian form, the advection term implicit in the velocity
# rows): Lagrangian particles pile up in the lid's downstream corner and leave a void in the
# upstream one, and the run stops within one lid transit (README, "Walls").
isph:
  scene: cavity_2d
  resolution: 128        # particles along the side
  reynolds: 100.0
  particles:
    move: false
  shifting:
    coefficient: 0.0
  time:
    end: 20.0            # steady to the table's precision
    cfl: 0.5
