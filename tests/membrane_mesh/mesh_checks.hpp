#pragma once
// Assertions every generated mesh must satisfy, shared by the mesh tests.
#include "membrane/mesh/mesh.hpp"
#include "membrane/mesh/topology.hpp"

#include <gtest/gtest.h>

namespace velarium::membrane::test {

// Consistent orientation, valid indices, no zero-area element, and every set
// refers to existing entities.
inline void expectWellFormed(const Mesh& mesh) {
  EXPECT_TRUE(consistentlyOriented(mesh));
  EXPECT_NO_THROW(checkElements(mesh, "test mesh"));
  for (const auto& [name, set] : mesh.nodeSets)
    for (int n : set) EXPECT_TRUE(n >= 0 && n < static_cast<int>(mesh.nodes.size())) << name;
  for (const auto& [name, set] : mesh.lineSets)
    for (int l : set) EXPECT_TRUE(l >= 0 && l < static_cast<int>(mesh.lines.size())) << name;
  for (const auto& [name, set] : mesh.triangleSets)
    for (int t : set) EXPECT_TRUE(t >= 0 && t < static_cast<int>(mesh.triangles.size())) << name;
}

}  // namespace velarium::membrane::test
