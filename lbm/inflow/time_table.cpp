#include "lbm/inflow/time_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace velarium::lbm {

TimeTable::TimeTable(std::vector<double> times, std::vector<double> factors)
    : times_(std::move(times)), factors_(std::move(factors)) {
  if (times_.size() != factors_.size() || times_.empty())
    throw std::invalid_argument("TimeTable: times and factors must be non-empty and of equal length");
  if (firstNonIncreasing(times_) >= 0) throw std::invalid_argument("TimeTable: times must increase");
}

double TimeTable::operator()(double t) const {
  if (times_.empty()) return 1;
  if (t <= times_.front()) return factors_.front();
  if (t >= times_.back()) return factors_.back();
  const auto hi = std::size_t(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const std::size_t lo = hi - 1;
  const double s = (t - times_[lo]) / (times_[hi] - times_[lo]);
  return factors_[lo] + s * (factors_[hi] - factors_[lo]);
}

int TimeTable::firstNonIncreasing(const std::vector<double>& times) {
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) return int(i);
  return -1;
}

}  // namespace velarium::lbm
