// Wind profiles and time tables against their closed forms, and the inlet
// values the fluid actually receives from a case.
#include "io/case/load_case.hpp"
#include "io/input_error.hpp"
#include "lbm/inflow/terrain_category.hpp"
#include "lbm/inflow/time_table.hpp"
#include "lbm/inflow/wind_profile.hpp"
#include "lbm/options/fluid_schema.hpp"
#include "lbm/solver/case_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace velarium::lbm;

TEST(WindProfile, LogarithmicFollowsTheLogLawAboveMinimumHeight) {
  WindProfile p;
  p.roughnessLength = 0.05;
  p.minimumHeight = 2;
  p.referenceHeight = 10;
  EXPECT_NEAR(p.factor(10), 1.0, 1e-15);
  EXPECT_NEAR(p.factor(40), std::log(40 / 0.05) / std::log(10 / 0.05), 1e-15);
  // Constant below z_min (EN 1991-1-4, 4.3.2).
  EXPECT_DOUBLE_EQ(p.factor(0.5), p.factor(2));
  // The log law's shear: du/d(ln z) is constant.
  const double a = p.factor(20) - p.factor(10), b = p.factor(40) - p.factor(20);
  EXPECT_NEAR(a, b, 1e-14);
}

TEST(WindProfile, PowerLaw) {
  WindProfile p;
  p.kind = WindProfileKind::PowerLaw;
  p.exponent = 0.2;
  p.referenceHeight = 10;
  p.minimumHeight = 0;
  EXPECT_NEAR(p.factor(20), std::pow(2.0, 0.2), 1e-15);
}

TEST(TimeTable, InterpolatesLinearlyAndHoldsOutside) {
  TimeTable t({0, 1, 3}, {1, 3, 2});
  EXPECT_DOUBLE_EQ(t(-1), 1);
  EXPECT_DOUBLE_EQ(t(0.5), 2);
  EXPECT_DOUBLE_EQ(t(2), 2.5);
  EXPECT_DOUBLE_EQ(t(5), 2);
  EXPECT_EQ(TimeTable::firstNonIncreasing({0, 1, 1}), 2);
  EXPECT_THROW(TimeTable({0, 2, 1}, {1, 1, 1}), std::invalid_argument);
}

namespace {

// Air at 1 m cells with a log-law inlet on x_min whose speed ramps from 0.5
// to 1.5 times `velocity` over 10 s.
FluidCase gustyWindInlet(std::array<int, 3> cells, std::array<double, 3> velocity) {
  FluidCase c;
  c.unitsInput.dx = 1.0;
  c.unitsInput.referenceVelocity = 40;
  c.unitsInput.viscosity = 1.5e-5;
  c.unitsInput.mach = 0.1;
  c.cells = cells;
  c.faces[0].type = FaceType::Velocity;
  c.faces[0].velocity = velocity;
  c.faces[0].profile = Profile::Wind;
  c.faces[0].wind.minimumHeight = 2;
  c.faces[0].timeFactor = TimeTable({0, 10}, {0.5, 1.5});
  return c;
}

}  // namespace

TEST(CaseGeometry, InletReceivesTheLogProfileTimesTheGustFactor) {
  const FluidCase c = gustyWindInlet({16, 16, 32}, {20, 0, 0});
  const Units units = c.units();
  const Geometry g = caseGeometry(c);
  EXPECT_TRUE(g.timeDependent);
  EXPECT_EQ(g.cellType({-1, 3, 7}), CellType::Velocity);
  const long step = units.stepsFor(5.0);  // factor 1 at t = 5 s
  std::array<double, 3> u{};
  double rho = 0;
  g.boundaryValue({-1, 3, 19}, step, u, rho);
  const double expected = 20 * c.faces[0].wind.factor(19.5) * (0.5 + double(step) * units.dt() / 10);
  EXPECT_NEAR(units.velocityToSI(u[0]), expected, 1e-12 * expected);
  EXPECT_EQ(u[1], 0);
}

// The fluid refreshes a time-dependent inlet through prepareBoundary (the
// profile and pressures once, the gust and turbulence per step); it must
// give exactly what boundaryValue gives cell by cell, on every ghost cell
// of the box (faces, edges and corners where inlet, outlet, slip and wall
// faces meet) and at several times.
TEST(CaseGeometry, PreparedBoundaryGivesExactlyTheBoundaryValues) {
  FluidCase c = gustyWindInlet({8, 12, 16}, {20, 1, 0});
  c.faces[0].turbulence.intensity = {0.1, 0.08, 0.05};
  c.faces[0].turbulence.lengthScale = {4, 2, 2};
  c.faces[1].type = FaceType::Pressure;
  c.faces[1].pressure = 3;
  c.faces[2].type = FaceType::Velocity;  // a second inlet, parabolic across the walls
  c.faces[2].velocity = {0, 5, 0};
  c.faces[2].profile = Profile::Parabolic;
  c.faces[3].type = c.faces[5].type = FaceType::Slip;
  c.faces[4].type = FaceType::Wall;
  const Geometry g = caseGeometry(c);
  ASSERT_TRUE(g.prepareBoundary);
  std::vector<std::array<long, 3>> cells;
  for (long z = -1; z <= c.cells[2]; ++z)
    for (long y = -1; y <= c.cells[1]; ++y)
      for (long x = -1; x <= c.cells[0]; ++x) {
        const bool ghost = x < 0 || y < 0 || z < 0 || x >= c.cells[0] || y >= c.cells[1] || z >= c.cells[2];
        const CellType t = g.cellType({x, y, z});
        if (ghost && (t == CellType::Velocity || t == CellType::Pressure)) cells.push_back({x, y, z});
      }
  const BoundarySampler sample = g.prepareBoundary(cells);
  const std::size_t n = cells.size();
  std::vector<double> values(4 * n);
  long velocityCells = 0;
  for (long step : {0L, 1L, 7L, 250L, 12345L}) {
    sample(step, values.data(), values.data() + 3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, 3> u{};
      double rho = 0;
      g.boundaryValue(cells[i], step, u, rho);
      velocityCells += u[0] != 0 || u[1] != 0;
      ASSERT_EQ(values[i], u[0]) << "cell " << i << " step " << step;
      ASSERT_EQ(values[n + i], u[1]) << "cell " << i << " step " << step;
      ASSERT_EQ(values[2 * n + i], u[2]) << "cell " << i << " step " << step;
      ASSERT_EQ(values[3 * n + i], rho) << "cell " << i << " step " << step;
    }
  }
  EXPECT_GT(velocityCells, 0);  // the comparison saw inlet values, not only zeros
}

namespace velarium::lbm {
namespace {

// The x_min inlet of a case whose log profile takes z0 and z_min from `wind`.
FaceBoundary inletOf(const std::string& wind) {
  io::Schema schema;
  declareFluidSchema(schema);
  const std::string yaml =
      "fluid: {dx: 1, viscosity: 1, reference_velocity: 40, mach: 0.1}\n"
      "domain:\n"
      "  min: [0, 0, 0]\n"
      "  max: [32, 16, 32]\n"
      "  x_min: {type: velocity, velocity: [20, 0, 0], profile: logarithmic, reference_height: 10, " + wind + "}\n"
      "  x_max: {type: pressure}\n"
      "  y_min: {type: periodic}\n"
      "  y_max: {type: periodic}\n"
      "  z_max: {type: slip}\n";
  return readFluidCase(io::loadCaseText(yaml, "terrain.yaml", schema)).faces[0];
}

}  // namespace

// A terrain category is the same profile as its z0 and z_min given by hand
// (EN 1991-1-4 Table 4.1), and a category with its own z0 is refused.
TEST(TerrainCategory, GivesTheProfileOfItsRoughnessAndMinimumHeight) {
  for (const auto& t : kTerrainCategories) {
    const FaceBoundary byName = inletOf("terrain_category: " + std::string(t.name));
    char keys[96];
    std::snprintf(keys, sizeof keys, "roughness_length: %.17g, minimum_height: %.17g", t.roughnessLength, t.minimumHeight);
    const FaceBoundary byValue = inletOf(keys);
    for (double z : {0.5, 1.5, 4.0, 9.0, 10.0, 30.0}) EXPECT_EQ(byName.wind.factor(z), byValue.wind.factor(z)) << t.name;
    EXPECT_EQ(byName.wind.factor(0.5), byName.wind.factor(t.minimumHeight)) << t.name;  // constant below z_min
  }
  EXPECT_NEAR(inletOf("terrain_category: III").wind.factor(30), std::log(30 / 0.3) / std::log(10 / 0.3), 1e-15);
  auto refusal = [](const std::string& wind) -> std::string {
    try {
      inletOf(wind);
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(refusal("terrain_category: II, roughness_length: 0.1").find("is set by terrain_category II"),
            std::string::npos);
  EXPECT_NE(refusal("minimum_height: 2").find("needs the roughness length z0"), std::string::npos);  // no z0 at all
}

}  // namespace velarium::lbm
