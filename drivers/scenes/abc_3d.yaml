# 3D decaying ABC (Beltrami) flow in [0, 2 pi]^3, A = B = C = 1 (nondimensional, rho = 1).
# Exact solution in REFERENCES.md section 4. Run: isph drivers/scenes/abc_3d.yaml
isph:
  scene: abc_3d
  resolution: 24         # particles per side
  fluid:
    viscosity: 0.1       # nu; Re = (A + B + C) / nu = 30
    density: 1.0
  flow:
    amplitude: 1.0       # A = B = C
  time:
    end: 1.0
    cfl: 0.25            # dt = cfl dx / (A + B + C)
    theta: 0.5
  neighbors:
    skin: 0.5
  particles:
    move: lagrangian     # with the flow (ale: plus the shifting velocity; fixed: on the lattice)
  shifting:
    coefficient: 0.05    # Xu et al.'s C (0: off; Lagrangian particles without shifting stop at Re 100)
