# Four-point tent in gusty wind, after the second example of the seed paper
# (Wuechner, Kupzok & Bletzinger 2007, section 5.2): a saddle-shaped membrane
# (PVC-coated polyester type I, 1 mm, uniform prestress 2.5 kN/m) with four
# edge cables prestressed to 50 kN (16 mm spiral strands), form-found by URS,
# in a logarithmic boundary layer (DIN 1055-4 / EN 1991-1-4 terrain category
# II: z0 = 0.05 m, z_min = 2 m) blowing along y whose speed at the reference
# height varies gust-like between 10 and 30 m/s; implicit coupling with
# Aitken relaxation, generalized-alpha for the membrane and cables.
#   velarium formfind cases/tent_in_gusts.yaml --out out/tent_form
#   velarium run cases/tent_in_gusts.yaml --out out/tent \
#       --set membrane.reference_state=out/tent_form/form_found.h5
# Differences from the seed: its masts and guy cables are replaced by fixed
# corners (10 m x 10 m plan, high corners at 7 m, low at 3 m: the seed's
# Figure 9 dimensions are not given numerically), the gust is a table of our
# choosing with the seed's range (its Figure 11 gives no numbers), the fluid
# is an LBM with Smagorinsky LES (the seed: SST with wall functions), and the
# run starts from rest with a 2 s ramp instead of a steady solution at 20 m/s.
# What to look at: the membrane following the gusts without delay (the seed's
# finding: small mass, high prestress), cable forces (timeseries.csv
# edge_k_force_max), Cp on both faces (fields/membrane.xmf) and the coupling
# effort (coupling.csv). Not a validation: the seed gives no numbers for it.
case:
  name: tent_in_gusts
  description: form-found four-point tent with edge cables in a gusty log-law wind (10-30 m/s), implicit Aitken coupling
time:
  end: 12.0
  monitor_interval: 0.1
  field_interval: 1.0
  checkpoint_interval: 2.0
fluid:
  dx: 0.5
  viscosity: 1.5e-5
  density: 1.2
  reference_velocity: 40
  mach: 0.1
  collision: recursive_regularized
  les: true
  block_size: 16
domain:
  min: [-16, -16, 0]
  max: [32, 48, 16]
  y_min:
    type: velocity
    velocity: [0, 30, 0]
    profile: logarithmic
    terrain_category: II   # EN 1991-1-4: z0 = 0.05 m, z_min = 2 m
    reference_height: 10
    time_factor: {times: [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factors: [0, 0.67, 0.5, 0.83, 1.0, 0.6, 0.33, 0.7, 0.95, 0.55, 0.8, 0.67]}
  y_max: {type: pressure, sponge_thickness: 6}
  x_min: {type: slip}
  x_max: {type: slip}
  z_min: {type: wall}
  z_max: {type: slip}
membrane:
  analysis: dynamics
  mesh:
    type: four_point_sail
    corner_1: [3, 7, 3]
    corner_2: [13, 7, 7]
    corner_3: [13, 17, 3]
    corner_4: [3, 17, 7]
    cells_12: 16
    cells_23: 16
  material:
    type: isotropic
    youngs_modulus: 6.0e8
    poisson_ratio: 0.3
    thickness: 1.0e-3
    density: 900
    prestress: [2.5e6, 2.5e6, 0]
  wrinkling: true
  cables:
    - {name: edge_1, lines: edge_1, EA: 3.2e7, prestress: 5.0e4, mass_per_length: 1.3}
    - {name: edge_2, lines: edge_2, EA: 3.2e7, prestress: 5.0e4, mass_per_length: 1.3}
    - {name: edge_3, lines: edge_3, EA: 3.2e7, prestress: 5.0e4, mass_per_length: 1.3}
    - {name: edge_4, lines: edge_4, EA: 3.2e7, prestress: 5.0e4, mass_per_length: 1.3}
  supports:
    - {set: corner_1}
    - {set: corner_2}
    - {set: corner_3}
    - {set: corner_4}
  loads:
    gravity: [0, 0, -9.81]
  dynamics:
    rho_infinity: 0.8
immersed_boundary:
  kernel: peskin4
  forcing_iterations: 4
  tangential: free_slip   # pressure loads only: a no-slip layer a kernel wide drags ~10x the real skin friction here
  marker_spacing: 1.0
  pressure_offset: 1.5
  dynamic_pressure: 240
coupling:
  scheme: implicit
  window: 0.05
  predictor: linear
  relaxation: {type: aitken, factor: 0.1}
  absolute_tolerance: 1.0e-4
  relative_tolerance: 1.0e-3
  max_iterations: 50
  on_nonconvergence: warn
monitors:
  - {name: w_centre, type: displacement, at: [8, 12, 5], component: uz}
  - {name: w_high_corner_side, type: displacement, at: [13, 12, 5], component: uz}
  - {name: u_10m, type: probe, at: [8, 0, 10], quantity: uy}
