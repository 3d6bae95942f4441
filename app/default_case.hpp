#pragma once
// The case `velarium run` runs when none is given: small, fast, and checked
// against a published reference (Ghia, Ghia & Shin 1982, Re = 100), so a
// fresh install shows at once that the fluid is right. It will become a
// small hanging membrane roof once the coupling lands.
namespace velarium::app {

inline constexpr const char* kDefaultCaseName = "built-in default case (lid-driven cavity, Re = 100)";

inline constexpr const char* kDefaultCase = R"(case:
  name: lid-driven-cavity
  description: quasi-2D lid-driven cavity at Re = 100 (1 m, lid 1 m/s, nu = 0.01 m^2/s); compare the centreline with Ghia, Ghia & Shin (1982) Table I
time:
  end: 20.0
  monitor_interval: 0.5
  field_interval: 10.0
fluid:
  dx: 0.015625
  viscosity: 0.01
  density: 1.0
  reference_velocity: 1.0
  mach: 0.1
  collision: trt
  block_size: 8
domain:
  min: [0, 0, 0]
  max: [1, 1, 0.125]
  y_max: {type: velocity, velocity: [1, 0, 0]}
  z_min: {type: periodic}
  z_max: {type: periodic}
monitors:
  - {name: u_centre, type: probe, at: [0.5, 0.5, 0.06], quantity: ux}
  - {name: u_upper, type: probe, at: [0.5, 0.8, 0.06], quantity: ux}
  - {name: v_right, type: probe, at: [0.8, 0.5, 0.06], quantity: uy}
)";

}  // namespace velarium::app
