#include "lbm/kernel/collision_model.hpp"

namespace velarium::lbm {

const char* toString(CollisionModel m) {
  switch (m) {
    case CollisionModel::BGK: return "bgk";
    case CollisionModel::TRT: return "trt";
    case CollisionModel::Regularized: return "regularized";
    case CollisionModel::RecursiveRegularized: return "recursive_regularized";
  }
  return "?";
}

}  // namespace velarium::lbm
