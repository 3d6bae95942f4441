# A cube building (10 m) in an atmospheric boundary layer: log-law inflow
# (EN 1991-1-4 terrain category II: z0 = 0.05 m, z_min = 2 m) with 20 m/s at
# 10 m, synthetic turbulence (spectral von Karman fields, Taylor's
# hypothesis), free-slip sides and top, wall ground, a pressure outlet with a
# sponge layer. Drag, lift and overturning moment of the building are
# timeseries.csv columns. A demonstration of the wind-tunnel keys, not a
# validation (coarse: 10 cells per building edge).
case:
  name: wind_tunnel_building
  description: cube building in a turbulent log-law boundary layer; loads by momentum exchange
time:
  end: 10.0
  monitor_interval: 0.1
fluid:
  dx: 1.0
  viscosity: 1.5e-5
  reference_velocity: 40
  mach: 0.1
  collision: recursive_regularized
  les: true
  block_size: 16
domain:
  min: [0, 0, 0]
  max: [128, 64, 64]
  x_min:
    type: velocity
    velocity: [20, 0, 0]
    profile: logarithmic
    terrain_category: II   # EN 1991-1-4: z0 = 0.05 m, z_min = 2 m
    reference_height: 10
    turbulence: {intensity: [0.15, 0.11, 0.08], length_scale: [16, 8, 6], seed: 1}
    time_factor: {times: [0, 5], factors: [0.2, 1.0]}
  x_max: {type: pressure, sponge_thickness: 16}
  y_min: {type: slip}
  y_max: {type: slip}
  z_min: {type: wall}
  z_max: {type: slip}
obstacles:
  - {name: building, type: box, min: [40, 27, 0], max: [50, 37, 10]}
monitors:
  - {name: drag, type: obstacle_force, obstacle: building, component: fx}
  - {name: lift, type: obstacle_force, obstacle: building, component: fz}
  - {name: overturning, type: obstacle_force, obstacle: building, component: my}
  - {name: u_10m, type: probe, at: [20, 32, 10], quantity: ux}
