#pragma once
// Prescribed-motion checks: a plate moving with a uniform flow feels no
// force (Galilean invariance of the forcing), and a plate oscillating
// harmonically gives a periodic force history, bitwise the same on one rank
// and on all ranks of options.comm.
#include "io/validation.hpp"

#include <vector>

namespace velarium::ibm {
std::vector<io::CheckResult> galileanPlate(const io::ValidationOptions& options);
std::vector<io::CheckResult> oscillatingPlate(const io::ValidationOptions& options);
// The spread Eulerian force equals the Lagrangian force (1e-12 relative).
std::vector<io::CheckResult> forceIdentity(const io::ValidationOptions& options);
}
