#include "membrane/formfinding/validation/catenoid.hpp"

#include "membrane/formfinding/form_finder.hpp"
#include "membrane/mesh/annulus.hpp"
#include "membrane/mesh/measure.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace velarium::membrane {

double catenoidNeck(double R, double H) {
  // g(a) = a cosh(H/a) − R has its minimum at H/a = 1.19968 (t tanh t = 1);
  // the stable catenoid is the root with the larger a, between that point and R.
  const double tStar = 1.1996786402577338;
  double lo = H / tStar, hi = R;
  if (lo * std::cosh(H / lo) > R) throw std::domain_error("no catenoid: the rings are too far apart (H/R > 0.6627)");
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::cosh(H / mid) > R ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

double catenoidArea(double a, double H) { return std::numbers::pi * a * (2 * H + a * std::sinh(2 * H / a)); }

CatenoidRun runCatenoid(double R, double H, int around, int along, double lambda) {
  // An even count puts a row of nodes on the neck at z = 0 (kept there by symmetry).
  if (along % 2 != 0) throw std::invalid_argument("catenoid: 'along' must be even, got " + std::to_string(along));
  const auto start = std::chrono::steady_clock::now();
  AnnulusOptions mesh;
  mesh.bottom = {R, -H};
  mesh.top = {R, H};
  mesh.around = around;
  mesh.along = along;
  FormFindingOptions o;
  o.stress = SurfaceStress::isotropic(1.0);
  o.fixed = {"ring_bottom", "ring_top"};
  o.lambda = lambda;
  o.tolerance = 1e-9;
  o.maxIterations = 2000;
  const FormFindingResult r = findForm(annulus(mesh), o);
  CatenoidRun run;
  run.neck = R;
  for (const auto& x : r.mesh.nodes) run.neck = std::min(run.neck, std::hypot(x.x(), x.y()));
  run.area = surfaceArea(r.mesh);
  run.iterations = r.iterations;
  run.converged = r.converged;
  run.residual = r.residual;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

std::vector<io::CheckResult> catenoidValidation(const io::ValidationOptions& options) {
  const std::string name = "catenoid";
  std::vector<io::CheckResult> checks;
  auto failIfNotConverged = [&](const CatenoidRun& run, const std::string& what) {
    if (!run.converged)
      checks.push_back({name, what + ": URS converged", 0, 1, 1, 0, false});
  };
  // Cells about equilateral on the start cylinder: 64 around (0.098 m)
  // and 12 per metre of height (0.083 m ≈ 0.098 · √3/2).
  const double R = 1.0;
  for (const double H : {0.5, 0.25}) {
    const int along = H == 0.5 ? 12 : 6;
    const double a = catenoidNeck(R, H);
    const CatenoidRun run = runCatenoid(R, H, 64, along);
    const std::string at = "H = " + std::string(H == 0.5 ? "0.5" : "0.25") + ", 64x" + std::to_string(along);
    failIfNotConverged(run, at);
    // The reference values the issue quotes, and the closed form they come from.
    const double quoted = H == 0.5 ? 0.848338 : 0.967521;
    checks.push_back(io::relativeCheck(name, "closed-form neck a (" + at + ") vs quoted", a, quoted, 1e-6));
    checks.push_back(io::relativeCheck(name, "neck radius (" + at + ")", run.neck, quoted, 2e-3));
    if (H == 0.5) checks.push_back(io::relativeCheck(name, "area (" + at + ")", run.area, 5.991797, 5e-3));
  }
  if (!options.full) return checks;

  // Mesh convergence at H = 0.5: the neck and area errors of the linear
  // triangles must fall as h², i.e. by 4 per halving of the cell size.
  const double a = catenoidNeck(R, 0.5), A = catenoidArea(a, 0.5);
  double neckError[3], areaError[3];
  const int around[3] = {32, 64, 128}, along[3] = {6, 12, 24};
  for (int k = 0; k < 3; ++k) {
    const CatenoidRun run = runCatenoid(R, 0.5, around[k], along[k]);
    failIfNotConverged(run, std::to_string(around[k]) + "x" + std::to_string(along[k]));
    neckError[k] = std::abs(run.neck - a) / a;
    areaError[k] = std::abs(run.area - A) / A;
    checks.push_back(io::relativeCheck(name, "neck radius (H = 0.5, " + std::to_string(around[k]) + "x" +
                                                 std::to_string(along[k]) + ")",
                                       run.neck, a, 2e-3));
  }
  for (int k = 1; k < 3; ++k) {
    const std::string step = std::to_string(around[k - 1]) + "->" + std::to_string(around[k]);
    checks.push_back(io::relativeCheck(name, "observed order of the neck error (" + step + ")",
                                       std::log2(neckError[k - 1] / neckError[k]), 2.0, 0.1));
    checks.push_back(io::relativeCheck(name, "observed order of the area error (" + step + ")",
                                       std::log2(areaError[k - 1] / areaError[k]), 2.0, 0.1));
  }
  // The homotopy parameter changes the path, not the converged shape.
  const CatenoidRun blended = runCatenoid(R, 0.5, 64, 12, 0.5);
  failIfNotConverged(blended, "lambda = 0.5");
  const CatenoidRun plain = runCatenoid(R, 0.5, 64, 12, 0.0);
  checks.push_back(io::relativeCheck(name, "neck with lambda = 0.5 vs lambda = 0 (64x12)", blended.neck, plain.neck, 1e-5));
  return checks;
}

}  // namespace velarium::membrane
