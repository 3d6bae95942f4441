#include "lbm/options/fluid_schema.hpp"

#include "lbm/inflow/terrain_category.hpp"
#include "lbm/options/obstacle_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace velarium::lbm {

namespace {
const char* kFaces[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> terrainCategoryChoices() {
  std::vector<std::string> names{"none"};
  for (const auto& t : kTerrainCategories) names.emplace_back(t.name);
  return names;
}

std::string terrainCategoryHelp() {
  std::string help = "EN 1991-1-4 terrain category (Table 4.1), setting roughness_length and minimum_height: ";
  for (const auto& t : kTerrainCategories)
    help += std::string(t.name) + " " + std::string(t.description) + " (z0 " + shortNumber(t.roughnessLength) +
            " m, z_min " + shortNumber(t.minimumHeight) + " m); ";
  return help + "none: give them as keys";
}
}  // namespace

void declareFluidSchema(io::Schema& schema) {
  auto& f = schema.section("fluid", "Lattice-Boltzmann fluid: physical properties and numerics");
  f.real("dx", "m", "cell edge length").required().greaterThan(0);
  f.real("viscosity", "m^2/s", "kinematic viscosity (air: 1.5e-5)").defaultValue(1.5e-5).greaterThan(0);
  f.real("density", "kg/m^3", "density (air: 1.2)").defaultValue(1.2).greaterThan(0);
  f.real("reference_velocity", "m/s", "largest velocity expected; sets the time step with `mach`")
      .required()
      .greaterThan(0);
  f.real("mach", "-", "lattice Mach number of reference_velocity (ignored when dt is given)")
      .defaultValue(0.1)
      .greaterThan(0)
      .atMost(0.2);
  f.real("dt", "s", "time step; when absent it follows from mach").greaterThan(0);
  f.choice("lattice", {"D3Q19", "D3Q27"}, "velocity set").defaultValue("D3Q19");
  f.choice("precision", {"double", "float"}, "real type of the populations").defaultValue("double");
  f.choice("collision", {"bgk", "trt", "regularized", "recursive_regularized"},
           "collision model; regularized stays stable at high Reynolds number; recursive_regularized adds the "
           "third-order Hermite terms to its equilibrium and rebuilt stress (Malaspinas 2015), more stable still "
           "at tau -> 1/2 in sheared flow")
      .defaultValue("trt");
  f.real("trt_magic", "-", "TRT magic parameter Lambda (3/16 puts halfway walls exactly)")
      .defaultValue(3.0 / 16.0)
      .greaterThan(0);
  f.boolean("les", "Smagorinsky eddy viscosity from the local non-equilibrium stress").defaultValue(false);
  f.real("smagorinsky", "-", "Smagorinsky constant C_s").defaultValue(0.14).atLeast(0).atMost(0.5);
  f.real("bulk_relaxation_time", "-",
         "collision regularized: relaxation time, in time steps, of the trace of the non-equilibrium stress, i.e. a "
         "bulk viscosity (2/9)(t_b - 1/2) dx^2/dt of its own; 1 damps the lattice's slow sound waves (start-up "
         "pressure waves between ground and top) without touching the shear. Absent: the shear relaxation time, the "
         "standard model")
      .greaterThan(0.5)
      .atMost(2);
  f.choice("les_wall_damping", {"none", "mason_thomson", "van_driest"},
           "les: none keeps the Smagorinsky length C_s dx everywhere; mason_thomson blends it with the mixing length "
           "of the log law, 1/l^n = 1/(C_s dx)^n + 1/(0.41 (d + z0))^n (Mason & Thomson 1992; coarse LES over rough "
           "ground); van_driest multiplies it by 1 - exp(-y+/A+), y+ = d u_tau/nu (Van Driest 1956; wall-resolved LES, "
           "first cell at y+ of a few: at y+ > 200 it damps nothing). d the distance to the nearest wall face or "
           "obstacle plus the roughness_length z0 of a log_law wall-function face (else 0); a mesh obstacle counts "
           "within 3 cells of its surface")
      .defaultValue("none");
  f.real("les_damping_exponent", "-", "n of the mason_thomson blend (larger: sharper switch between the two lengths)")
      .defaultValue(2.0)
      .atLeast(1)
      .atMost(8);
  f.real("les_friction_velocity", "m/s",
         "u_tau of van_driest's wall units (needed by it, used by nothing else); over a log-law inflow u* = 0.41 "
         "u_ref / ln(z_ref/z0)")
      .greaterThan(0);
  f.real("les_van_driest_constant", "-", "A+ of van_driest's damping").defaultValue(26.0).greaterThan(0);
  f.integer("block_size", "cells", "edge of the cubic blocks the domain is cut into").defaultValue(16).atLeast(4).atMost(256);
  f.vector3("initial_velocity", "m/s", "uniform initial velocity").defaultValue(std::array<double, 3>{0, 0, 0});
  f.vector3("body_force", "N/m^3", "uniform body force per unit volume (e.g. a pressure gradient)")
      .defaultValue(std::array<double, 3>{0, 0, 0});

  auto& d = schema.section("domain", "The box the fluid fills");
  d.vector3("min", "m", "lower corner").required();
  d.vector3("max", "m", "upper corner; each extent must be a whole number of blocks of block_size*dx").required();
  for (const char* face : kFaces) {
    auto& b = d.section(face, std::string("boundary at the ") + face + " face");
    b.choice("type", {"wall", "periodic", "velocity", "pressure", "slip"},
             "wall: no-slip; periodic: wraps to the opposite face; velocity: moving wall or inlet; pressure: outlet; "
             "slip: free-slip symmetry plane (specular reflection: no normal flow, no shear)")
        .defaultValue("wall");
    b.vector3("velocity", "m/s", "wall or inlet velocity (the maximum for a parabolic profile)")
        .defaultValue(std::array<double, 3>{0, 0, 0});
    b.choice("profile", {"uniform", "parabolic", "logarithmic", "power_law"},
             "inlet profile: uniform; parabolic across the face's wall-bounded directions; logarithmic or power_law "
             "wind over the height (velocity is then the value at reference_height)")
        .defaultValue("uniform");
    b.choice("terrain_category", terrainCategoryChoices(), terrainCategoryHelp()).defaultValue("none");
    b.real("roughness_length", "m",
           "z0 of the logarithmic profile and of the log_law wall function (EN 1991-1-4 terrain II: 0.05); needed by "
           "them unless terrain_category gives it")
        .greaterThan(0);
    b.real("minimum_height", "m",
           "z_min: below it the wind profile is constant (EN terrain II: 2); 0 when absent, unless terrain_category "
           "gives it")
        .atLeast(0);
    b.real("reference_height", "m", "height at which `velocity` is reached by a wind profile").defaultValue(10.0).greaterThan(0);
    b.real("power_exponent", "-", "alpha of the power-law profile").defaultValue(0.16).greaterThan(0).atMost(1);
    b.choice("vertical_axis", {"x", "y", "z"}, "axis along which a wind profile's height is measured (from domain.min)")
        .defaultValue("z");
    auto& tf = b.optionalSection("time_factor", "the velocity times a factor of time (gusts, ramps): a table, linear between points");
    tf.realList("times", "s", "strictly increasing times").required().minSize(1);
    tf.realList("factors", "-", "factor at each time (as many as times)").required().minSize(1);
    b.real("pressure", "Pa", "gauge pressure p - p_ref of an outlet").defaultValue(0.0);
    auto& tu = b.optionalSection(
        "turbulence",
        "synthetic inflow turbulence: a divergence-free spectral (FFTW) random field with the von Karman tensor "
        "(Mann 1998 without shear, Shinozuka & Deodatis 1996), frozen and carried in with Taylor's hypothesis, "
        "imposed on the first fluid layer; components: along the face normal, then the other two axes in x, y, z "
        "order");
    tu.vector3("intensity", "-", "turbulence intensity sigma_i / |velocity| of each component, each in [0, 1]").required();
    tu.vector3("length_scale", "m", "integral length scale of each component along the stream, each > 0").required();
    tu.integer("seed", "-", "seed of the random field (same seed, same field)").defaultValue(1).atLeast(0);
    b.choice("wall_function", {"none", "log_law"},
             "wall faces: none keeps halfway bounce-back; log_law (coarse LES over rough ground) makes the face a "
             "slip plane and takes the log-law wall shear stress tau_w = rho u*^2, u* = 0.41 |u_1| / ln(z_1/z0), from "
             "the first fluid cell (z_1 = dx/2; z0 = roughness_length, 0 < z0 < dx/2)")
        .defaultValue("none");
    b.real("sponge_thickness", "m",
           "pressure outlet: thickness of an absorbing layer in front of it, relaxing toward the outlet density and "
           "the opposite inlet's velocity (0: none)")
        .defaultValue(0.0)
        .atLeast(0);
    b.real("sponge_strength", "-", "relaxation rate per time step at the face (it falls quadratically to 0 inside)")
        .defaultValue(0.05)
        .greaterThan(0)
        .atMost(0.25);
  }
  declareObstacleSchema(schema);
}

FluidCase readFluidCase(const io::Config& root) {
  FluidCase c;
  const io::Config f = root.section("fluid");
  c.lattice = f.string("lattice");
  c.precision = f.string("precision");
  const std::string& col = f.string("collision");
  c.collision.model = col == "bgk" ? CollisionModel::BGK : col == "trt" ? CollisionModel::TRT : CollisionModel::Regularized;
  c.collision.recursive = col == "recursive_regularized";
  c.collision.magic = f.real("trt_magic");
  c.collision.les = f.boolean("les");
  c.collision.smagorinsky = f.real("smagorinsky");
  if (f.has("bulk_relaxation_time")) {
    if (c.collision.model != CollisionModel::Regularized)
      f.fail("bulk_relaxation_time",
             "is a parameter of collision: regularized (or recursive_regularized); remove it or set that collision");
    c.collision.bulkTau = f.real("bulk_relaxation_time");
  }
  const std::string& damping = f.string("les_wall_damping");
  using Law = LesWallDamping::Law;
  c.lesWallDamping.law = damping == "mason_thomson" ? Law::MasonThomson : damping == "van_driest" ? Law::VanDriest : Law::None;
  c.lesWallDamping.exponent = f.real("les_damping_exponent");
  c.lesWallDamping.aPlus = f.real("les_van_driest_constant");
  if (c.lesWallDamping.enabled() && !c.collision.les)
    f.fail("les_wall_damping", "damps the Smagorinsky eddy viscosity: set les: true, or les_wall_damping: none");
  if (c.lesWallDamping.law == Law::VanDriest) {
    if (!f.has("les_friction_velocity"))
      f.fail("les_wall_damping",
             "van_driest needs les_friction_velocity (m/s, u_tau of its wall units y+ = d u_tau/nu); over a log-law "
             "inflow u* = 0.41 u_ref / ln(z_ref/z0)");
    c.lesWallDamping.frictionVelocity = f.real("les_friction_velocity");
  } else if (f.has("les_friction_velocity")) {
    f.fail("les_friction_velocity", "is used only by les_wall_damping: van_driest; remove it or set that damping");
  }
  c.blockSize = int(f.integer("block_size"));
  c.initialVelocity = f.vector3("initial_velocity");
  c.bodyForce = f.vector3("body_force");
  c.unitsInput.dx = f.real("dx");
  c.unitsInput.viscosity = f.real("viscosity");
  c.unitsInput.density = f.real("density");
  c.unitsInput.referenceVelocity = f.real("reference_velocity");
  if (f.has("dt")) c.unitsInput.dt = f.real("dt");
  else c.unitsInput.mach = f.real("mach");

  const Units u = c.units();
  if (auto p = u.machProblem()) f.fail(f.has("dt") ? "dt" : "mach", *p);
  if (auto p = u.tauProblem(c.collision.model == CollisionModel::Regularized || c.collision.les))
    f.fail(f.has("dt") ? "dt" : "dx", *p);
  c.collision.tau = u.tau();

  const io::Config d = root.section("domain");
  c.min = d.vector3("min");
  c.max = d.vector3("max");
  const double dx = c.unitsInput.dx;
  for (int a = 0; a < 3; ++a) {
    const double extent = c.max[a] - c.min[a];
    if (!(extent > 0)) d.fail("max", "must exceed domain.min on every axis");
    const double cells = extent / dx;
    const long rounded = std::lround(cells);
    if (std::abs(cells - rounded) > 1e-6 * std::max(1.0, cells) || rounded % c.blockSize != 0) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "extent %.6g m on axis %c is %.4g cells: it must be a whole multiple of "
                    "fluid.block_size (%d) cells of fluid.dx (%.6g m)",
                    extent, "xyz"[a], cells, c.blockSize, dx);
      d.fail("max", buf);
    }
    c.cells[a] = int(rounded);
  }
  for (int i = 0; i < 6; ++i) {
    const io::Config b = d.section(kFaces[i]);
    FaceBoundary& fb = c.faces[i];
    const std::string& t = b.string("type");
    fb.type = t == "wall"       ? FaceType::Wall
              : t == "periodic" ? FaceType::Periodic
              : t == "velocity" ? FaceType::Velocity
              : t == "slip"     ? FaceType::Slip
                                : FaceType::Pressure;
    fb.velocity = b.vector3("velocity");
    const std::string& profile = b.string("profile");
    fb.profile = profile == "parabolic" ? Profile::Parabolic : profile == "uniform" ? Profile::Uniform : Profile::Wind;
    fb.wind.kind = profile == "power_law" ? WindProfileKind::PowerLaw : WindProfileKind::Logarithmic;
    // z0 and z_min: from the terrain category, or given, not both.
    const char* roughnessKey = "roughness_length";
    if (const auto category = terrainCategory(b.string("terrain_category"))) {
      for (const char* key : {"roughness_length", "minimum_height"})
        if (b.has(key))
          b.fail(key, "is set by terrain_category " + std::string(category->name) + " (z0 = " +
                          shortNumber(category->roughnessLength) + " m, z_min = " +
                          shortNumber(category->minimumHeight) + " m): remove one of the two");
      fb.wind.roughnessLength = category->roughnessLength;
      fb.wind.minimumHeight = category->minimumHeight;
      roughnessKey = "terrain_category";
    } else {
      fb.wind.roughnessLength = b.has("roughness_length") ? b.real("roughness_length") : 0;
      fb.wind.minimumHeight = b.has("minimum_height") ? b.real("minimum_height") : 0;
    }
    fb.wind.referenceHeight = b.real("reference_height");
    fb.wind.exponent = b.real("power_exponent");
    fb.verticalAxis = b.string("vertical_axis")[0] - 'x';
    const bool logProfile = fb.profile == Profile::Wind && fb.wind.kind == WindProfileKind::Logarithmic;
    const bool wallFunction = b.string("wall_function") == "log_law";
    const char* needsRoughness =
        "needs the roughness length z0: set roughness_length (m) or terrain_category (0, I, II, III or IV of "
        "EN 1991-1-4)";
    if (logProfile && !(fb.wind.roughnessLength > 0)) b.fail("profile", needsRoughness);
    if (logProfile && fb.wind.referenceHeight <= fb.wind.roughnessLength)
      b.fail("reference_height", std::string("must exceed the roughness length (") + roughnessKey +
                                     "), or the logarithmic profile has no positive velocity");
    if (fb.profile == Profile::Wind && fb.verticalAxis == i / 2)
      b.fail("vertical_axis", "is normal to this face: a wind profile varies across the face, choose another axis");
    double maxFactor = 1;
    if (b.has("time_factor")) {
      const io::Config tf = b.section("time_factor");
      const auto& times = tf.realList("times");
      const auto& factors = tf.realList("factors");
      if (times.size() != factors.size()) tf.fail("factors", "must have as many values as times");
      if (int k = TimeTable::firstNonIncreasing(times); k >= 0)
        tf.fail("times", "must increase strictly (value " + std::to_string(k) + " does not)");
      for (double v : factors) {
        if (!(v >= 0)) tf.fail("factors", "must be non-negative");
        maxFactor = std::max(maxFactor, v);
      }
      fb.timeFactor = TimeTable(times, factors);
    }
    fb.pressure = b.real("pressure");
    const double speed = std::sqrt(fb.velocity[0] * fb.velocity[0] + fb.velocity[1] * fb.velocity[1] +
                                   fb.velocity[2] * fb.velocity[2]);
    if (b.has("turbulence")) {
      const io::Config tu = b.section("turbulence");
      fb.turbulence.intensity = tu.vector3("intensity");
      fb.turbulence.lengthScale = tu.vector3("length_scale");
      fb.turbulence.seed = std::uint64_t(tu.integer("seed"));
      for (double v : fb.turbulence.intensity)
        if (!(v >= 0 && v <= 1)) tu.fail("intensity", "must lie in [0, 1] for every component (a fraction of the speed)");
      for (double v : fb.turbulence.lengthScale)
        if (!(v > 0)) tu.fail("length_scale", "must be positive for every component");
      if (fb.type != FaceType::Velocity) tu.fail("is for velocity inlets: set type: velocity or remove turbulence");
      if (fb.turbulence.enabled() && speed <= 0)
        b.fail("velocity", "is zero: synthetic turbulence needs a mean inflow speed to carry it in");
      for (double v : fb.turbulence.intensity) maxFactor = std::max(maxFactor, 1.0 + 3 * v);  // 3 sigma peaks
    }
    fb.wallFunction = wallFunction;
    if (fb.wallFunction) {
      if (fb.type != FaceType::Wall) b.fail("wall_function", "is for wall faces: set type: wall or wall_function: none");
      if (!(fb.wind.roughnessLength > 0)) b.fail("wall_function", needsRoughness);
      if (!(fb.wind.roughnessLength < 0.5 * dx))
        b.fail(roughnessKey,
               "gives z0 = " + shortNumber(fb.wind.roughnessLength) + " m, not below half a cell (dx/2 = " +
                   std::to_string(0.5 * dx) +
                   " m, the first cell centre) for the log-law wall function: lower the roughness length or coarsen "
                   "fluid.dx");
    }
    fb.spongeThickness = b.real("sponge_thickness");
    fb.spongeStrength = b.real("sponge_strength");
    if (fb.spongeThickness > 0 && fb.type != FaceType::Pressure)
      b.fail("sponge_thickness", "is for pressure outlets: set type: pressure or remove the sponge");
    if (fb.spongeThickness >= c.max[i / 2] - c.min[i / 2])
      b.fail("sponge_thickness", "is not smaller than the domain extent across this face");
    double peak = speed * maxFactor;
    if (fb.profile == Profile::Wind) {
      // The profile's largest value in the domain, at the top.
      const double top = c.max[fb.verticalAxis] - c.min[fb.verticalAxis];
      peak *= std::max(1.0, fb.wind.factor(top));
    }
    if (fb.type == FaceType::Velocity && peak > c.unitsInput.referenceVelocity * (1 + 1e-9))
      b.fail("velocity", "reaches " + std::to_string(peak) +
                             " m/s (with profile and time factor), more than fluid.reference_velocity, which sets the "
                             "time step: raise fluid.reference_velocity");
  }
  for (int a = 0; a < 3; ++a) {
    const bool lo = c.faces[2 * a].type == FaceType::Periodic, hi = c.faces[2 * a + 1].type == FaceType::Periodic;
    if (lo != hi)
      d.section(kFaces[lo ? 2 * a + 1 : 2 * a])
          .fail("type", std::string("must be periodic too: domain.") + kFaces[lo ? 2 * a : 2 * a + 1] +
                            " is periodic, and periodicity pairs opposite faces");
  }
  c.obstacles = readObstacles(root, c.min, c.max);
  // Multi-reflection's post-collision correction uses the fixed odd
  // relaxation rate of BGK or TRT (LES and the regularized model vary it).
  const auto obstacleConfigs = root.list("obstacles");
  for (std::size_t k = 0; k < c.obstacles.size(); ++k)
    if (c.obstacles[k].multireflection && (c.collision.les || c.collision.model == CollisionModel::Regularized))
      obstacleConfigs[k].fail("wall", "multireflection needs fluid.collision bgk or trt with les: false (its correction "
                                      "uses their fixed odd relaxation rate): use wall: central or interpolated here");
  return c;
}

}  // namespace velarium::lbm
