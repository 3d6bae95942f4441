#pragma once
// The structural model built from a Mesh: nodes with 3 translational DOF
// (dof 3·node + direction), supports per DOF, membrane and cable elements
// with their sections, and the reference configuration they are measured
// from. Displacements live in the solvers, not here.
#include "membrane/elements/section.hpp"
#include "membrane/elements/surface.hpp"
#include "membrane/mesh/mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace velarium::membrane {

template <class Shape>
struct SurfaceElement {
  std::array<int, Shape::nodes> nodes;
  int section = -1;  // index into Model::membraneSections(); -1 = none assigned
  SurfaceReference<Shape> ref;
};

struct CableElement {
  std::array<int, 2> nodes;
  int section = 0;    // index into Model::cableSections()
  double length = 0;  // reference length, m
  int line = -1;      // index into Mesh::lines
};

class Model {
 public:
  explicit Model(Mesh mesh);

  const Mesh& mesh() const { return mesh_; }
  int nodeCount() const { return static_cast<int>(reference_.size()); }
  int dofCount() const { return 3 * nodeCount(); }

  // The configuration strains are measured from. Form finding (URS) moves it
  // to the current shape every iteration; each call recomputes the element
  // reference data (O(elements)).
  const std::vector<Eigen::Vector3d>& reference() const { return reference_; }
  void setReference(std::vector<Eigen::Vector3d> X);

  // Supports (zero displacement) per DOF; direction 0, 1, 2 = x, y, z.
  void fix(int node, int direction);
  void fix(const std::string& nodeSet, std::array<bool, 3> directions = {true, true, true});
  bool fixed(int dof) const { return fixed_[dof] != 0; }

  // Sections: for all surface elements, or for the triangles/quads of a named
  // set; cables for the lines of a named line set.
  void setMembraneSection(const MembraneSection& s);
  void setMembraneSection(const std::string& elementSet, const MembraneSection& s);
  void addCables(const std::string& lineSet, const CableSection& s);

  const std::vector<SurfaceElement<Triangle>>& triangles() const { return triangles_; }
  const std::vector<SurfaceElement<Quad>>& quads() const { return quads_; }
  const std::vector<CableElement>& cables() const { return cables_; }
  const std::vector<MembraneSection>& membraneSections() const { return membraneSections_; }
  const std::vector<CableSection>& cableSections() const { return cableSections_; }
  // Changing a section's prestress (form finding) needs no refresh; changing
  // its direction does: call setReference(reference()).
  MembraneSection& membraneSection(int i) { return membraneSections_[i]; }
  CableSection& cableSection(int i) { return cableSections_[i]; }
  int surfaceCount() const { return static_cast<int>(triangles_.size() + quads_.size()); }

  // Named node set; an unknown name throws, listing the known ones.
  const std::vector<int>& nodeSet(const std::string& name) const;

  // Throws std::invalid_argument naming the first surface element without a
  // section; solvers call it before they start.
  void check() const;

 private:
  template <class Shape>
  void refresh(SurfaceElement<Shape>& e, int id) const;
  static void checkSection(const MembraneSection& s);

  Mesh mesh_;
  std::vector<Eigen::Vector3d> reference_;
  std::vector<char> fixed_;
  std::vector<SurfaceElement<Triangle>> triangles_;
  std::vector<SurfaceElement<Quad>> quads_;
  std::vector<CableElement> cables_;
  std::vector<MembraneSection> membraneSections_;
  std::vector<CableSection> cableSections_;
};

}  // namespace velarium::membrane
