# Hanging membrane roof in wind, after the first example of the seed paper
# (Wuechner, Kupzok & Bletzinger 2007, section 5.1): a PVC-coated polyester
# membrane (type I, 1 mm) of 10 m span, hanging under its own weight between
# two supports, in a quasi-2D channel (periodic across the depth) with a
# parabolic inflow of 26 m/s maximum; generalized-alpha for the membrane,
# implicit coupling with Aitken relaxation in windows of 0.1 s, as there
# (explicit coupling was unstable for every window of 0.01 to 0.1 s).
# Differences from the seed: the fluid is an LBM with Smagorinsky LES in place
# of SST with wall functions; the supports stand free in the channel (the
# seed's rigid walls under the roof are left out, so no closed air volume is
# trapped below it); the roof's sag (0.5 m) is given as a parabola with the
# matching prestress H / t, H = w L^2 / (8 f) = 10 N/m^2 x 100 m^2 / 4 m =
# 245 N/m -> 2.45e5 Pa, instead of a form finding under self weight.
# What to look at: the roof's movement and the following oscillation
# (fields/membrane.xmf, timeseries.csv w_mid), the coupling effort per
# window (coupling.csv) and the pressure coefficients on both faces
# (fields/membrane.xmf cell data cp_plus, cp_minus, dcp; per marker in
# fields/markers.xmf). Not a validation: the seed gives no numbers for it
# beyond Table I's relative coupling effort (Aitken 27-28 % of r = 0.1).
# The immersed boundary is free slip (pressure loads only): with no slip,
# the fluid layer a kernel wide that the sheet drags along loaded the span
# with 344 N in the first 0.1 s of the ramp and compressed the lee half
# until its Newton failed in window 0 (tests/app/showcase_cases.sh).
# Measured (free slip, recursive regularized, coarse: --set fluid.dx=0.5
# --set fluid.block_size=4 --set immersed_boundary.pressure_offset=1.5
# --set time.end=3; 2026-12-21): 3 s in 4.0 min on one shared core, 707
# coupling iterations in 30 windows (23.6 per window, 5 in the first, 27-35
# around 0.8-1.0 s); mid-span up 0.061 m at 0.9 s, then down to -0.45 m at
# 3 s under a net load of -11.1 kN (-1.3 q over the roof; the integrated
# pressure jump at the probes, 3 cells off, gives -3.85 kN: this grid is too
# coarse for the probes). The plain regularized model gives the same within
# 3 % (692 iterations, -0.446 m, -10.85 kN); the shipped wind cases use the
# recursive one because the plain one grows a spanwise noise in sheared flow
# at the air's viscosity (lbm/validation/README.md, atmospheric boundary
# layer). Without the seed's walls under the roof both faces are in the stream, so the sagging
# roof is pushed down, not lifted as in the seed. The wind ramps up over
# 3 s, as the seed's runs start from a developed flow.
case:
  name: hanging_roof
  description: quasi-2D hanging membrane roof (10 m span) in a 26 m/s parabolic channel flow, implicit Aitken coupling
time:
  end: 8.0
  monitor_interval: 0.1
  field_interval: 0.5
fluid:
  dx: 0.25
  viscosity: 1.5e-5
  density: 1.2
  reference_velocity: 30
  mach: 0.1
  collision: recursive_regularized
  les: true
  block_size: 8
domain:
  min: [0, 0, 0]
  max: [48, 2, 16]
  x_min: {type: velocity, velocity: [26, 0, 0], profile: parabolic, time_factor: {times: [0, 3], factors: [0, 1]}}
  x_max: {type: pressure, sponge_thickness: 4}
  y_min: {type: periodic}
  y_max: {type: periodic}
  z_min: {type: wall}
  z_max: {type: wall}
membrane:
  analysis: dynamics
  wrinkling: true
  mesh: {type: rectangle, length_x: 10, length_y: 2, cells_x: 40, cells_y: 4, origin: [12, 0, 8.5], sag: 0.5, elements: quads}
  material:
    type: isotropic
    youngs_modulus: 6.0e8
    poisson_ratio: 0.3
    thickness: 1.0e-3
    density: 1000
    prestress: [2.45e5, 0, 0]
  supports:
    - {set: edge_xmin}
    - {set: edge_xmax}
    - {set: all, x: false, y: true, z: false}
  loads:
    gravity: [0, 0, -9.81]
  dynamics:
    rho_infinity: 0.8
immersed_boundary:
  kernel: peskin4
  forcing_iterations: 4
  tangential: free_slip   # pressure loads only: a no-slip layer a kernel wide drags ~10x the real skin friction here
  marker_spacing: 1.0
  pressure_offset: 0.75
  dynamic_pressure: 405.6
coupling:
  scheme: implicit
  window: 0.1
  predictor: linear
  relaxation: {type: aitken, factor: 0.1}
  absolute_tolerance: 1.0e-4
  relative_tolerance: 1.0e-3
  max_iterations: 50
  on_nonconvergence: warn
monitors:
  - {name: w_mid, type: displacement, at: [17, 1, 8], component: uz}
  - {name: w_quarter, type: displacement, at: [14.5, 1, 8.1], component: uz}
  - {name: u_above, type: probe, at: [17, 1, 11], quantity: ux}
  - {name: p_above, type: probe, at: [17, 1, 9], quantity: p}
  - {name: p_below, type: probe, at: [17, 1, 7], quantity: p}
