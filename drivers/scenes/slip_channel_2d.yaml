# Poiseuille flow between partial-slip plates: the Robin condition -du/dn = beta u on both walls
# (beta -> infinity: no-slip; beta = 0: free slip). Reference: the steady profile
# u = F / (2 nu) [y (H - y) + H / beta]; the run goes to steady state.
isph:
  scene: slip_channel_2d
  resolution: 40
  channel:
    width: 1.0
    length: 0.5
  fluid:
    viscosity: 1.0
  flow:
    body_force: 8.0
  walls:
    slip: 10.0           # beta, 1/length
  time:
    end: 1.5
    cfl: 0.25
