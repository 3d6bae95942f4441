#pragma once
// Mean wind profiles over height above the ground, as factors of the
// velocity given at the reference height.
//   logarithmic  u(z) = u_ref ln(max(z, z_min)/z0) / ln(z_ref/z0)
//                (EN 1991-1-4, 4.3.2: c_r(z) = k_r ln(z/z0), constant below z_min)
//   power law    u(z) = u_ref (max(z, z_min)/z_ref)^alpha
namespace velarium::lbm {

enum class WindProfileKind { Logarithmic, PowerLaw };

struct WindProfile {
  WindProfileKind kind = WindProfileKind::Logarithmic;
  double roughnessLength = 0.05;  // z0, m (EN terrain category II)
  double minimumHeight = 2.0;     // z_min, m (category II with z0; a case giving only z0 gets 0)
  double referenceHeight = 10.0;  // z_ref, m
  double exponent = 0.16;         // alpha (power law)

  double factor(double height) const;
};

}  // namespace velarium::lbm
