#include "ibm/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace velarium::ibm {

namespace {

using Vec = std::array<double, 3>;
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Rodrigues: r rotated by angle |w| t about w.
Vec rotate(const Vec& r, const Vec& w, double t) {
  const double s = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (s == 0) return r;
  const Vec k{w[0] / s, w[1] / s, w[2] / s};
  const double a = s * t, c = std::cos(a), sn = std::sin(a);
  const Vec kr = cross(k, r);
  const double kd = k[0] * r[0] + k[1] * r[1] + k[2] * r[2];
  Vec out;
  for (int d = 0; d < 3; ++d) out[d] = r[d] * c + kr[d] * sn + k[d] * kd * (1 - c);
  return out;
}

}  // namespace

Surface PrescribedMotion::at(const Surface& ref, double t) const {
  Surface s = ref;
  s.velocities.assign(s.nodes.size(), {0, 0, 0});
  Vec shift{0, 0, 0}, v{0, 0, 0};
  if (kind == Kind::Harmonic) {
    const double w = 2 * std::numbers::pi * frequency;
    for (int d = 0; d < 3; ++d) {
      shift[d] = amplitude[d] * std::sin(w * t + phase);
      v[d] = amplitude[d] * w * std::cos(w * t + phase);
    }
  } else if (kind == Kind::Table) {
    if (times.empty() || times.size() != displacements.size())
      throw std::invalid_argument("prescribed motion: the table needs as many displacements as times");
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    if (it == times.begin()) shift = displacements.front();
    else if (it == times.end()) shift = displacements.back();
    else {
      const std::size_t i = std::size_t(it - times.begin());
      const double h = times[i] - times[i - 1], a = (t - times[i - 1]) / h;
      for (int d = 0; d < 3; ++d) {
        shift[d] = (1 - a) * displacements[i - 1][d] + a * displacements[i][d];
        v[d] = (displacements[i][d] - displacements[i - 1][d]) / h;
      }
    }
  }
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (kind == Kind::Rigid) {
      const Vec r = rotate({ref.nodes[i][0] - centre[0], ref.nodes[i][1] - centre[1], ref.nodes[i][2] - centre[2]},
                           angularVelocity, t);
      const Vec wr = cross(angularVelocity, r);
      for (int d = 0; d < 3; ++d) {
        s.nodes[i][d] = centre[d] + r[d] + velocity[d] * t;
        s.velocities[i][d] = wr[d] + velocity[d];
      }
    } else {
      for (int d = 0; d < 3; ++d) {
        s.nodes[i][d] = ref.nodes[i][d] + shift[d];
        s.velocities[i][d] = v[d];
      }
    }
  }
  return s;
}

}  // namespace velarium::ibm
