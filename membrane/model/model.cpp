#include "membrane/model/model.hpp"

#include <stdexcept>
#include <string>

namespace velarium::membrane {
namespace {

template <class Map>
std::string known(const Map& sets) {
  std::string s;
  for (const auto& [name, _] : sets) s += (s.empty() ? "" : ", ") + name;
  return s.empty() ? "(none)" : s;
}

void checkNode(int node, int count, const char* what) {
  if (node < 0 || node >= count)
    throw std::invalid_argument(std::string(what) + ": node " + std::to_string(node) +
                                " does not exist (the mesh has " + std::to_string(count) + " nodes)");
}

}  // namespace

Model::Model(Mesh mesh) : mesh_(std::move(mesh)), reference_(mesh_.nodes), fixed_(3 * mesh_.nodes.size(), 0) {
  const int n = nodeCount();
  for (size_t i = 0; i < mesh_.triangles.size(); ++i) {
    for (int v : mesh_.triangles[i]) checkNode(v, n, ("triangle " + std::to_string(i)).c_str());
    triangles_.push_back({mesh_.triangles[i], -1, {}});
  }
  for (size_t i = 0; i < mesh_.quads.size(); ++i) {
    for (int v : mesh_.quads[i]) checkNode(v, n, ("quad " + std::to_string(i)).c_str());
    quads_.push_back({mesh_.quads[i], -1, {}});
  }
}

template <class Shape>
void Model::refresh(SurfaceElement<Shape>& e, int id) const {
  if (e.section < 0) return;
  NodeMatrix<Shape> X;
  for (int I = 0; I < Shape::nodes; ++I) X.col(I) = reference_[e.nodes[I]];
  e.ref = surfaceReference<Shape>(X, membraneSections_[e.section].direction, Shape::name, id);
}

void Model::setReference(std::vector<Eigen::Vector3d> X) {
  if (static_cast<int>(X.size()) != nodeCount())
    throw std::invalid_argument("setReference: got " + std::to_string(X.size()) + " positions for " +
                                std::to_string(nodeCount()) + " nodes");
  reference_ = std::move(X);
  for (size_t i = 0; i < triangles_.size(); ++i) refresh(triangles_[i], static_cast<int>(i));
  for (size_t i = 0; i < quads_.size(); ++i) refresh(quads_[i], static_cast<int>(i));
  for (auto& c : cables_) c.length = (reference_[c.nodes[1]] - reference_[c.nodes[0]]).norm();
}

void Model::fix(int node, int direction) {
  checkNode(node, nodeCount(), "fix");
  if (direction < 0 || direction > 2)
    throw std::invalid_argument("fix: direction must be 0, 1 or 2 (x, y, z), got " + std::to_string(direction));
  fixed_[3 * node + direction] = 1;
}

void Model::fix(const std::string& set, std::array<bool, 3> directions) {
  for (int node : nodeSet(set))
    for (int d = 0; d < 3; ++d)
      if (directions[d]) fix(node, d);
}

void Model::checkSection(const MembraneSection& s) {
  if (!(s.thickness > 0))
    throw std::invalid_argument("membrane section: thickness must be positive, got " + std::to_string(s.thickness) + " m");
  if (!(s.density >= 0))
    throw std::invalid_argument("membrane section: density must not be negative, got " + std::to_string(s.density) + " kg/m^3");
  if (!(s.C(0, 0) > 0 && s.C(1, 1) > 0 && s.C(2, 2) > 0))
    throw std::invalid_argument("membrane section: the material law has no positive modulus (use isotropicPlaneStress or orthotropicPlaneStress)");
}

void Model::setMembraneSection(const MembraneSection& s) {
  checkSection(s);
  membraneSections_.push_back(s);
  const int id = static_cast<int>(membraneSections_.size()) - 1;
  for (size_t i = 0; i < triangles_.size(); ++i) {
    triangles_[i].section = id;
    refresh(triangles_[i], static_cast<int>(i));
  }
  for (size_t i = 0; i < quads_.size(); ++i) {
    quads_[i].section = id;
    refresh(quads_[i], static_cast<int>(i));
  }
}

void Model::setMembraneSection(const std::string& set, const MembraneSection& s) {
  const auto t = mesh_.triangleSets.find(set);
  const auto q = mesh_.quadSets.find(set);
  if (t == mesh_.triangleSets.end() && q == mesh_.quadSets.end())
    throw std::invalid_argument("unknown element set '" + set + "'; triangle sets: " + known(mesh_.triangleSets) +
                                "; quad sets: " + known(mesh_.quadSets));
  checkSection(s);
  membraneSections_.push_back(s);
  const int id = static_cast<int>(membraneSections_.size()) - 1;
  if (t != mesh_.triangleSets.end())
    for (int i : t->second) {
      triangles_.at(i).section = id;
      refresh(triangles_[i], i);
    }
  if (q != mesh_.quadSets.end())
    for (int i : q->second) {
      quads_.at(i).section = id;
      refresh(quads_[i], i);
    }
}

void Model::addCables(const std::string& set, const CableSection& s) {
  const auto it = mesh_.lineSets.find(set);
  if (it == mesh_.lineSets.end())
    throw std::invalid_argument("unknown line set '" + set + "'; known line sets: " + known(mesh_.lineSets));
  if (!(s.EA > 0))
    throw std::invalid_argument("cable section for '" + set + "': EA must be positive, got " + std::to_string(s.EA) + " N");
  if (!(s.massPerLength >= 0))
    throw std::invalid_argument("cable section for '" + set + "': mass per length must not be negative");
  cableSections_.push_back(s);
  const int id = static_cast<int>(cableSections_.size()) - 1;
  for (int line : it->second) {
    const auto& l = mesh_.lines.at(line);
    for (int v : l) checkNode(v, nodeCount(), ("line " + std::to_string(line)).c_str());
    const double L = (reference_[l[1]] - reference_[l[0]]).norm();
    if (!(L > 0))
      throw std::invalid_argument("line " + std::to_string(line) + " (nodes " + std::to_string(l[0]) + ", " +
                                  std::to_string(l[1]) + ") has zero length");
    cables_.push_back({l, id, L, line});
  }
}

const std::vector<int>& Model::nodeSet(const std::string& name) const {
  const auto it = mesh_.nodeSets.find(name);
  if (it == mesh_.nodeSets.end())
    throw std::invalid_argument("unknown node set '" + name + "'; known node sets: " + known(mesh_.nodeSets));
  return it->second;
}

void Model::check() const {
  for (size_t i = 0; i < triangles_.size(); ++i)
    if (triangles_[i].section < 0)
      throw std::invalid_argument("triangle " + std::to_string(i) + " has no membrane section: call setMembraneSection");
  for (size_t i = 0; i < quads_.size(); ++i)
    if (quads_[i].section < 0)
      throw std::invalid_argument("quad " + std::to_string(i) + " has no membrane section: call setMembraneSection");
}

}  // namespace velarium::membrane
