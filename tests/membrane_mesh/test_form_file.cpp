// Form-finding results saved to HDF5 and read back unchanged, on 1 and 2 ranks.
#include "membrane/formfinding/form_file.hpp"
#include "membrane/formfinding/form_finder.hpp"
#include "membrane/mesh/sail.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>

namespace velarium::membrane {
namespace {

TEST(FormFile, RoundTripOfASailWithCables) {
  SailOptions s;
  s.n12 = s.n23 = 6;
  FormFindingOptions o;
  o.stress = {2.0, 1.0, 0.0, Eigen::Vector3d(1, 1, 0)};
  o.cableForce = {{"edge_cable", 3.0}};
  o.fixed = {"corner_1", "corner_2", "corner_3", "corner_4"};
  o.normalOnly = true;
  o.maxIterations = 20;
  const FormFindingResult r = findForm(fourPointSail(s), o);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto path = std::filesystem::temp_directory_path() / ("velarium_form_np" + std::to_string(size) + ".h5");
  saveFormFound(r, path, MPI_COMM_WORLD);
  const FormFindingResult back = loadFormFound(path, MPI_COMM_WORLD);
  ASSERT_EQ(back.mesh.nodes.size(), r.mesh.nodes.size());
  for (size_t k = 0; k < r.mesh.nodes.size(); ++k) EXPECT_EQ(back.mesh.nodes[k], r.mesh.nodes[k]);
  EXPECT_EQ(back.mesh.triangles, r.mesh.triangles);
  EXPECT_EQ(back.mesh.lines, r.mesh.lines);
  EXPECT_EQ(back.mesh.nodeSets, r.mesh.nodeSets);
  EXPECT_EQ(back.mesh.lineSets, r.mesh.lineSets);
  EXPECT_EQ(back.lineForce, r.lineForce);
  ASSERT_EQ(back.triangleStress.size(), r.triangleStress.size());
  EXPECT_EQ(back.triangleStress[5].t1, r.triangleStress[5].t1);
  EXPECT_EQ(back.triangleStress[5].n11, 2.0);
  EXPECT_EQ(back.iterations, r.iterations);
  EXPECT_EQ(back.residual, r.residual);
}

TEST(FormFile, RefusesOtherFiles) {
  EXPECT_THROW(loadFormFound("/nonexistent/velarium_form.h5", MPI_COMM_WORLD), std::runtime_error);
}

}  // namespace
}  // namespace velarium::membrane
