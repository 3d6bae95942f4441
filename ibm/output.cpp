#include "ibm/output.hpp"

namespace velarium::ibm {

MarkerRecord markerRecord(const Markers& m, const TwoSidedPressure& p, const OutputScale& s) {
  MarkerRecord r;
  const int n = m.size();
  SurfaceField normal{"normal", 3, {}}, area{"area", 1, {}}, traction{"traction", 3, {}};
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      r.points.push_back(s.origin[a] + s.dx * m.position[i][a]);
      normal.data.push_back(m.normal[i][a]);
      traction.data.push_back(-m.force[i][a] * s.pressure);
    }
    r.cells.push_back(i);
    area.data.push_back(m.area[i] * s.dx * s.dx);
  }
  auto scaled = [&](const char* name, const std::vector<double>& v, double f) {
    SurfaceField out{name, 1, v};
    for (auto& x : out.data) x *= f;
    return out;
  };
  r.fields = {normal,
              area,
              traction,
              scaled("p_plus", p.plus, s.pressure),
              scaled("p_minus", p.minus, s.pressure),
              scaled("dp", p.jump, s.pressure),
              scaled("cp_plus", p.cpPlus, 1),
              scaled("cp_minus", p.cpMinus, 1),
              scaled("dcp", p.cpJump, 1)};
  return r;
}

std::vector<SurfaceField> elementFields(const Markers& m, const TwoSidedPressure& p, int elements,
                                        const OutputScale& s) {
  auto dp = elementMean(m, p.jump, elements);
  for (auto& x : dp) x *= s.pressure;
  return {{"dp", 1, dp},
          {"cp_plus", 1, elementMean(m, p.cpPlus, elements)},
          {"cp_minus", 1, elementMean(m, p.cpMinus, elements)},
          {"dcp", 1, elementMean(m, p.cpJump, elements)}};
}

}  // namespace velarium::ibm
