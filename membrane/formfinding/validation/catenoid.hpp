#pragma once
// Catenoid by form finding: a soap film (isotropic unit surface stress)
// between two coaxial rings of radius R at z = ±H is the catenoid
// r(z) = a·cosh(z/a) with a·cosh(H/a) = R (the larger root: the stable one),
// area π·a·(2H + a·sinh(2H/a)). The URS result must find its neck radius a.
#include "io/validation.hpp"

#include <vector>

namespace velarium::membrane {

// Neck radius a of the stable catenoid; throws std::domain_error if the rings
// are too far apart for one (H/R > 0.6627).
double catenoidNeck(double R, double H);
double catenoidArea(double a, double H);

struct CatenoidRun {
  double neck = 0;  // smallest node distance from the axis, m
  double area = 0;  // m²
  int iterations = 0;
  bool converged = false;
  double residual = 0;
  double seconds = 0;
};

// Form finding from the cylinder between the rings, with `around` cells
// around and `along` (even) cells from ring to ring.
CatenoidRun runCatenoid(double R, double H, int around, int along, double lambda = 0.0);

// Checks: H = 0.5 neck (0.2 %) and area (0.5 %), H = 0.25 neck (0.2 %);
// with options.full also the mesh convergence (observed order of the neck
// error between successive refinements, which must be about 2).
std::vector<io::CheckResult> catenoidValidation(const io::ValidationOptions& options);

}  // namespace velarium::membrane
