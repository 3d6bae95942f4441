# expect: an obstacle's name or its column
# A monitor named like an obstacle's automatic force column.
case:
  name: box_in_channel
  description: a box in force-driven channel flow; its loads in timeseries.csv
time:
  end: 2.0
  monitor_interval: 1.0
  checkpoint_interval: 2.0
fluid:
  dx: 0.0625
  viscosity: 0.01
  density: 1.0
  reference_velocity: 0.1
  mach: 0.1
  block_size: 8
  body_force: [0.004, 0, 0]
domain:
  min: [0, 0, 0]
  max: [1, 1, 0.5]
  x_min: {type: periodic}
  x_max: {type: periodic}
  z_min: {type: periodic}
  z_max: {type: periodic}
obstacles:
  - {name: box, type: box, min: [0.4, 0.4, 0.1], max: [0.6, 0.6, 0.4]}
monitors:
  - {name: box.fx, type: probe, at: [0.2, 0.5, 0.25], quantity: ux}
