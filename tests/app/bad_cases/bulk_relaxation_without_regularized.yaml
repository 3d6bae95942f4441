# expect: is a parameter of collision: regularized
# A bulk relaxation time with a collision model that has no use for it.
case:
  name: channel
  description: force-driven plane Poiseuille flow; centre velocity against G H^2/(8 rho nu) = 0.05 m/s
time:
  end: 2.0
  monitor_interval: 0.1
  checkpoint_interval: 1.0
fluid:
  dx: 0.0625
  viscosity: 0.01
  density: 1.0
  reference_velocity: 0.1
  mach: 0.1
  block_size: 8
  body_force: [0.004, 0, 0]
  les: true
  bulk_relaxation_time: 1.0
domain:
  min: [0, 0, 0]
  max: [0.5, 1, 0.5]
  x_min: {type: periodic}
  x_max: {type: periodic}
  y_min: {type: wall}
  y_max: {type: wall}
  z_min: {type: periodic}
  z_max: {type: periodic}
monitors:
  - {name: u_centre, type: probe, at: [0.25, 0.5, 0.25], quantity: ux}
