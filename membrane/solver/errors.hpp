#pragma once
// Runtime failures of the structural solvers. The message names the place
// (nodes, load step, time step) and the likely cause.
#include <stdexcept>

namespace velarium::membrane {

// The system matrix is singular: the message lists the nodes and directions
// nothing holds.
struct SingularStructure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Newton did not converge (a load step in statics, a time step in dynamics).
struct ConvergenceFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace velarium::membrane
