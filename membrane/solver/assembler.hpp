#pragma once
// Global assembly for a Model. The free DOF are numbered once; the sparsity
// pattern of the free×free matrix is built once, and each element keeps the
// positions of its entries in the value array, so every later assembly only
// writes values in place (no triplets, no search, no allocation).
#include "membrane/material/tension_field.hpp"
#include "membrane/model/loads.hpp"
#include "membrane/model/model.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace velarium::membrane {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, compressed

class Assembler {
 public:
  explicit Assembler(const Model& model);

  const Model& model() const { return model_; }
  int equationCount() const { return equations_; }
  // Equation of each DOF, -1 where the DOF is fixed; and the DOF of each equation.
  const std::vector<int>& equationOfDof() const { return eq_; }
  const std::vector<int>& dofOfEquation() const { return dof_; }

  Eigen::VectorXd reduce(const Eigen::VectorXd& full) const;
  Eigen::VectorXd expand(const Eigen::VectorXd& reduced) const;  // zeros on fixed DOF

  // A free×free matrix with the pattern and all values zero.
  SparseMatrix pattern() const;

  // Internal force (full size) at displacement u (full size); if K is given
  // (from pattern()) its values become the tangent. If states is given it
  // receives the wrinkling state per integration point: triangles (1 each)
  // first, then quads (4 each).
  void internal(const Eigen::VectorXd& u, Eigen::VectorXd& f, SparseMatrix* K,
                std::vector<WrinkleState>* states = nullptr) const;

  // Deformation-independent loads times factor: self weight, nodal, external.
  Eigen::VectorXd deadLoads(const Loads& loads, double factor) const;

  // Adds the follower pressure times factor to fext (full size) and, if K is
  // given, subtracts its derivative from K (K is the tangent of f_int − f_ext).
  void addPressure(const Loads& loads, double factor, const Eigen::VectorXd& u, Eigen::VectorXd& fext,
                   SparseMatrix* K) const;

  // Consistent or row-sum lumped mass, values into M (from pattern()).
  void mass(bool lumped, SparseMatrix& M) const;

 private:
  template <class Element, int n>
  void scatterPositions(const std::vector<Element>& elements, const SparseMatrix& P, std::vector<int>& pos) const;
  template <int n>
  void scatter(const int* pos, const Eigen::Matrix<double, 3 * n, 3 * n>& k, SparseMatrix& K) const;
  Eigen::Vector3d position(int node, const Eigen::VectorXd& u) const {
    return model_.reference()[node] + u.segment<3>(3 * node);
  }

  const Model& model_;
  int equations_ = 0;
  std::vector<int> eq_, dof_;
  SparseMatrix pattern_;
  std::vector<int> triPos_, quadPos_, cablePos_;  // per element (3n)² positions, -1 if fixed
};

}  // namespace velarium::membrane
