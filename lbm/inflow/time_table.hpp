#pragma once
// A factor over time from a table of (t, factor) points, linear between
// them and held constant outside: gusts and ramps of an inflow.
#include <vector>

namespace velarium::lbm {

class TimeTable {
 public:
  TimeTable() = default;  // factor 1 at all times
  // times strictly increasing, same length as factors (checked by the caller's schema).
  TimeTable(std::vector<double> times, std::vector<double> factors);

  double operator()(double t) const;
  bool constant() const { return times_.empty(); }
  // Index of the first time that does not exceed its predecessor, or -1.
  static int firstNonIncreasing(const std::vector<double>& times);

 private:
  std::vector<double> times_, factors_;
};

}  // namespace velarium::lbm
