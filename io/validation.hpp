#pragma once
// A validation is a named physics check against an analytic solution or a
// published reference. The same function backs a CTest test (which asserts
// every check passes) and `velarium validate NAME` (which prints them).
#include <mpi.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace velarium::io {

struct CheckResult {
  std::string name;      // validation name, e.g. "hencky"
  std::string quantity;  // what was compared, e.g. "w0/a (nu=0.3)"
  double value = 0;      // computed
  double reference = 0;  // analytic or published
  double error = 0;      // as the tolerance is stated (relative unless the quantity says otherwise)
  double tolerance = 0;
  bool pass = false;
};

struct ValidationOptions {
  bool full = false;               // the long version (`--full`), else the quick one
  MPI_Comm comm = MPI_COMM_WORLD;  // ranks that take part
};

struct Validation {
  std::string name;         // what `velarium validate NAME` takes
  std::string description;  // one line: what and against which reference
  std::function<std::vector<CheckResult>(const ValidationOptions&)> run;
};

// Relative error |value-reference|/|reference| and pass flag in one place.
inline CheckResult relativeCheck(std::string name, std::string quantity, double value,
                                 double reference, double tolerance) {
  CheckResult r{std::move(name), std::move(quantity), value, reference, 0, tolerance, false};
  r.error = reference != 0 ? std::abs(value - reference) / std::abs(reference) : std::abs(value);
  r.pass = r.error <= tolerance;
  return r;
}

}  // namespace velarium::io
