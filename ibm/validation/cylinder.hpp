#pragma once
// IB cylinder (a closed ring of markers, quasi-2D) in the Schäfer & Turek
// (1996) benchmark 2D-1, Re = 20: drag coefficient against 5.5795.
#include "io/validation.hpp"

#include <vector>

namespace velarium::ibm {
std::vector<io::CheckResult> schaeferTurek2D1(const io::ValidationOptions& options);
}
