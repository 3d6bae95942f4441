#pragma once
// A zero-thickness plate spanning a channel's whole cross-section, with a
// body force driving the flow: the flux through it against the unobstructed
// Poiseuille flux (issue 5: at most 0.5 %).
#include "io/validation.hpp"

#include <vector>

namespace velarium::ibm {
std::vector<io::CheckResult> plateLeakage(const io::ValidationOptions& options);
}
