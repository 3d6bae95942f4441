// Every named obstacle's force and moment are columns of timeseries.csv
// (OBSTACLE.fx .. OBSTACLE.mz). A box in the middle of a force-driven
// channel (walls at y = 0 and 1 m, periodic x and z):
//  - it is pushed downstream, and by the mirror symmetry of the channel
//    about y = 1/2 and its periodicity in z it feels no transverse force;
//  - moments about two points obey the transport rule M_B = M_A + (A - B) x F
//    (the same flow, the moment taken about another point).
// Run on 1 and 2 ranks.
#include "app/case_schema.hpp"
#include "app/fluid_run.hpp"
#include "io/case/load_case.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using namespace velarium;

namespace {

const char* kChannelWithBox = R"(case:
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
  - {name: u_centre, type: probe, at: [0.2, 0.5, 0.25], quantity: ux}
)";

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// The last row of DIR/timeseries.csv by column name.
std::map<std::string, double> lastRow(const std::filesystem::path& dir) {
  std::ifstream in(dir / "timeseries.csv");
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::map<std::string, double> row;
  std::stringstream h(header), v(last);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(v, value, ',')) row[name] = std::stod(value);
  return row;
}

std::map<std::string, double> run(const std::string& tag, const std::vector<std::string>& set) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto dir = std::filesystem::temp_directory_path() / ("velarium_obstacle_loads_" + tag + "_np" + std::to_string(size));
  if (rank() == 0) std::filesystem::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  const io::Config config = io::loadCaseText(kChannelWithBox, "box_in_channel.yaml", app::caseSchema(), set);
  app::RunOptions options;
  options.out = dir;
  options.caseLabel = "box_in_channel.yaml";
  EXPECT_EQ(app::runFluidCase(config, options, MPI_COMM_WORLD), 0);
  MPI_Barrier(MPI_COMM_WORLD);
  auto row = lastRow(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank() == 0) std::filesystem::remove_all(dir);
  return row;
}

}  // namespace

TEST(ObstacleLoads, AreColumnsAndObeyTheMomentTransportRule) {
  const auto a = run("centre", {});  // about the box's centre A = (0.5, 0.5, 0.25)
  const std::array<double, 3> A{0.5, 0.5, 0.25}, B{0.5, 0.2, 0.25};
  const auto b = run("below", {"obstacles.0.moment_about=[0.5, 0.2, 0.25]"});
  for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) ASSERT_TRUE(a.count(std::string("box.") + c)) << c;
  ASSERT_TRUE(a.count("u_centre"));
  const std::array<double, 3> F{a.at("box.fx"), a.at("box.fy"), a.at("box.fz")};
  const std::array<double, 3> MA{a.at("box.mx"), a.at("box.my"), a.at("box.mz")};
  const std::array<double, 3> MB{b.at("box.mx"), b.at("box.my"), b.at("box.mz")};
  EXPECT_GT(F[0], 0);
  EXPECT_LT(std::abs(F[1]), 1e-6 * F[0]);
  EXPECT_LT(std::abs(F[2]), 1e-6 * F[0]);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(F[k], (std::array<double, 3>{b.at("box.fx"), b.at("box.fy"), b.at("box.fz")})[k]);
  const std::array<double, 3> r{A[0] - B[0], A[1] - B[1], A[2] - B[2]};
  const std::array<double, 3> transported{MA[0] + r[1] * F[2] - r[2] * F[1], MA[1] + r[2] * F[0] - r[0] * F[2],
                                          MA[2] + r[0] * F[1] - r[1] * F[0]};
  // Here M_B,z = -0.3 F_x: a moment the centre does not see.
  EXPECT_GT(std::abs(MB[2]), 0.2 * F[0]);
  // Round-off: each link's momentum exchange carries the rest pressure, which
  // cancels between opposite faces, so the sums lose about 8 digits of F.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(MB[k], transported[k], 1e-6 * 0.3 * F[0]) << k;
}
