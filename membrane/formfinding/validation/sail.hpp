#pragma once
// Four-point sail with edge cables by form finding: two high and two low
// corners, isotropic surface stress n (N/m) and cable force S (N) in all four
// edges. The membrane pulls each cable with n per unit length, square to
// the cable in the surface, so in equilibrium S·κ = n: every edge cable is an
// arc of radius S/n (S/(σ·t) with stress σ and thickness t).
#include "io/validation.hpp"

#include <vector>

namespace velarium::membrane {

// Checks: form finding converges, and the mean radius of each edge cable is
// S/n within 2 %. options.full uses a finer mesh.
std::vector<io::CheckResult> sailValidation(const io::ValidationOptions& options);

}  // namespace velarium::membrane
