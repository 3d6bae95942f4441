#include "membrane/formfinding/detail/urs_assembly.hpp"

#include "membrane/formfinding/urs_cable.hpp"
#include "membrane/formfinding/urs_membrane.hpp"

#include <stdexcept>
#include <string>

namespace velarium::membrane::detail {
namespace {

template <class Shape, size_t N>
void addElements(const std::vector<std::array<int, N>>& elements, const std::vector<Eigen::Matrix2d>& sigma,
                 const std::vector<Eigen::Vector3d>& warp, double lambda, const std::vector<Eigen::Vector3d>& X,
                 const std::vector<Eigen::Vector3d>& x, Eigen::VectorXd& R,
                 std::vector<Eigen::Triplet<double>>* K) {
  UrsNodes<Shape> Xe, xe;
  UrsVector<Shape> f;
  UrsMatrix<Shape> k;
  for (size_t e = 0; e < elements.size(); ++e) {
    const auto& nodes = elements[e];
    for (size_t I = 0; I < N; ++I) {
      Xe.col(I) = X[nodes[I]];
      xe.col(I) = x[nodes[I]];
    }
    try {
      const auto ref = ursReference<Shape>(Xe, warp[e]);
      ursInternal<Shape>(ref, xe, sigma[e], lambda, f, K ? &k : nullptr);
    } catch (const std::domain_error& err) {
      throw std::runtime_error(std::string("form finding: ") + Shape::name + " " + std::to_string(e) + " (nodes " +
                               std::to_string(nodes[0]) + ", " + std::to_string(nodes[1]) + ", " +
                               std::to_string(nodes[2]) + (N == 4 ? ", " + std::to_string(nodes[3]) : "") +
                               "): " + err.what() +
                               "; the prescribed stress cannot be carried by this shape (try a smaller lambda, "
                               "regularization, or a finer start mesh)");
    }
    for (size_t I = 0; I < N; ++I) {
      R.segment<3>(3 * nodes[I]) += f.template segment<3>(3 * I);
      if (!K) continue;
      for (size_t J = 0; J < N; ++J)
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            K->emplace_back(3 * nodes[I] + a, 3 * nodes[J] + b, k(3 * I + a, 3 * J + b));
    }
  }
}

}  // namespace

void assembleUrs(const Mesh& mesh, const UrsLoading& loading, const std::vector<Eigen::Vector3d>& X,
                 const std::vector<Eigen::Vector3d>& x, Eigen::VectorXd& R,
                 std::vector<Eigen::Triplet<double>>* K) {
  R.setZero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  if (K) K->clear();
  addElements<UrsTriangle>(mesh.triangles, loading.triangleSigma, loading.triangleWarp, loading.lambda, X, x, R, K);
  addElements<UrsQuad>(mesh.quads, loading.quadSigma, loading.quadWarp, loading.lambda, X, x, R, K);
  UrsCableVector f;
  UrsCableMatrix k;
  for (size_t l = 0; l < mesh.lines.size(); ++l) {
    const double force = loading.lineForce[l];
    if (force == 0) continue;
    const auto [a, b] = mesh.lines[l];
    try {
      ursCable(X[a], X[b], x[a], x[b], force, loading.lambda, f, K ? &k : nullptr);
    } catch (const std::domain_error& err) {
      throw std::runtime_error("form finding: line " + std::to_string(l) + " (nodes " + std::to_string(a) + ", " +
                               std::to_string(b) + "): " + err.what());
    }
    const int dof[2] = {3 * a, 3 * b};
    for (int I = 0; I < 2; ++I) {
      R.segment<3>(dof[I]) += f.segment<3>(3 * I);
      if (!K) continue;
      for (int J = 0; J < 2; ++J)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) K->emplace_back(dof[I] + i, dof[J] + j, k(3 * I + i, 3 * J + j));
    }
  }
}

}  // namespace velarium::membrane::detail
