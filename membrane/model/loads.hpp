#pragma once
// Loads on a Model. Statics scales all of them by the load factor; dynamics
// applies them as they are, plus the force vector handed to advance().
#include <Eigen/Core>

#include <vector>

namespace velarium::membrane {

struct NodalForce {
  int node = 0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N
};

struct Loads {
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // m/s²; self weight of membranes and cables
  std::vector<NodalForce> nodal;
  // Follower pressure (Pa) along the current normal of each surface element
  // (g1×g2, counter-clockwise node order): uniform plus, if not empty, one
  // value per surface element (triangles first, then quads).
  double pressure = 0;
  std::vector<double> elementPressure;
  // Nodal force vector (size Model::dofCount(), or empty) set from outside:
  // what the coupling supplies each iteration. Entries on fixed DOF go to
  // the supports.
  Eigen::VectorXd external;

  bool hasPressure() const {
    if (pressure != 0) return true;
    for (double p : elementPressure)
      if (p != 0) return true;
    return false;
  }
};

}  // namespace velarium::membrane
