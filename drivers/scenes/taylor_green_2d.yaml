# 2D Taylor-Green vortex in the periodic box [0, 2 pi]^2 (nondimensional: U = 1, rho = 1,
# length 1 = 1/wavenumber), Re = U / nu = 1. Exact solution in REFERENCES.md section 4.
# Run: isph drivers/scenes/taylor_green_2d.yaml [--set resolution=128 --set time.end=1]
isph:
  scene: taylor_green_2d
  resolution: 64         # particles per side
  fluid:
    viscosity: 1.0       # nu
    density: 1.0
  flow:
    amplitude: 1.0       # U
  time:
    end: 0.5
    cfl: 0.25            # dt = cfl dx / U (or set time.dt)
    theta: 0.5           # Crank-Nicolson
  neighbors:
    skin: 0.5            # spacings
  particles:
    move: lagrangian     # with the flow (ale: plus the shifting velocity; fixed: on the lattice)
  shifting:
    coefficient: 0.05    # Xu et al.'s C (0: off; Lagrangian particles without shifting stop at Re 100)
