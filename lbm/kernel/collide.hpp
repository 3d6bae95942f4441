#pragma once
// Collision of a chunk of W cells held in registers/L1 as f[Q][W]. Every
// arithmetic statement is a loop over the W lanes, so the compiler emits
// straight SIMD code; the direction loops are unrolled at compile time.
//
// Populations are stored as deviations from the rest weights (f_i - w_i):
// this keeps float rounding small at low Mach number and costs nothing.
#include "lbm/kernel/collision_model.hpp"
#include "lbm/kernel/hermite3.hpp"
#include "lbm/lattice.hpp"

#include <cmath>

namespace velarium::lbm {

template <class Real>
struct KernelConstants {
  Real omega;       // 1/tau
  Real omegaMinus;  // TRT antisymmetric rate
  Real tau;
  Real lesFactor;   // 18*sqrt(2)*Cs^2
  Real magic;
  Real omegaBulk;   // rate of the stress trace (regularized), if bulkOwn
  bool bulkOwn;
  bool recursive;   // recursive regularization (regularized)
  explicit KernelConstants(const CollisionParams& p)
      : omega(Real(1.0 / p.tau)),
        omegaMinus(Real(1.0 / (p.magic / (p.tau - 0.5) + 0.5))),
        tau(Real(p.tau)),
        lesFactor(Real(18.0 * std::sqrt(2.0) * p.smagorinsky * p.smagorinsky)),
        magic(Real(p.magic)),
        omegaBulk(Real(p.bulkTau > 0 ? 1.0 / p.bulkTau : 0.0)),
        bulkOwn(p.bulkTau > 0),
        recursive(p.recursive || p.model == CollisionModel::RecursiveRegularized) {}
};

#define VEL_LANES _Pragma("GCC ivdep") for (int w = 0; w < W; ++w)

// A x + B y + C z for a lattice direction (A, B, C), its zero terms left
// out: IEEE arithmetic cannot drop 0 * x (x may be infinite, and -0 + 0 is
// +0), so written out every zero component costs a multiply and an add,
// 15 of each per cell and per dot product on D3Q19 (on 32^3 blocks the
// kernel runs at about half the memory bandwidth, bound by its chunks'
// length). The remaining terms keep their order; only where the compiler
// fuses a product into a multiply-add may a result round differently
// (about 1 value in 60 moved by an ulp in a direct comparison).
template <auto A, auto B, auto C, class Real>
inline __attribute__((always_inline)) Real directionDot(Real x, Real y, Real z) {
  if constexpr (A == 0 && B == 0 && C == 0) return Real(0);
  else if constexpr (A == 0 && B == 0) return Real(C) * z;
  else if constexpr (A == 0 && C == 0) return Real(B) * y;
  else if constexpr (B == 0 && C == 0) return Real(A) * x;
  else if constexpr (A == 0) return Real(B) * y + Real(C) * z;
  else if constexpr (B == 0) return Real(A) * x + Real(C) * z;
  else if constexpr (C == 0) return Real(A) * x + Real(B) * y;
  else return Real(A) * x + Real(B) * y + Real(C) * z;
}

template <class L, class Real, int W, CollisionModel M, bool LES, bool Forced>
inline __attribute__((always_inline)) void collideChunk(Real (&f)[L::Q][W], const Real* __restrict fx,
                                                        const Real* __restrict fy, const Real* __restrict fz,
                                                        const KernelConstants<Real>& k, Real* __restrict rhoOut,
                                                        Real* __restrict uxOut, Real* __restrict uyOut,
                                                        Real* __restrict uzOut,
                                                        const Real* __restrict lesScale = nullptr) {
  constexpr int Q = L::Q;
  Real drho[W], ux[W], uy[W], uz[W], rho[W], usq[W];
  Real Fx[W], Fy[W], Fz[W];
  VEL_LANES { drho[w] = 0; ux[w] = 0; uy[w] = 0; uz[w] = 0; }
  staticFor<Q>([&]<int i>() {
    constexpr Real cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2];
    VEL_LANES {
      drho[w] += f[i][w];
      if constexpr (cx != 0) ux[w] += cx * f[i][w];
      if constexpr (cy != 0) uy[w] += cy * f[i][w];
      if constexpr (cz != 0) uz[w] += cz * f[i][w];
    }
  });
  VEL_LANES {
    if constexpr (Forced) { Fx[w] = fx[w]; Fy[w] = fy[w]; Fz[w] = fz[w]; }
    else { Fx[w] = 0; Fy[w] = 0; Fz[w] = 0; }
    rho[w] = Real(1) + drho[w];
    const Real inv = Real(1) / rho[w];
    ux[w] = (ux[w] + Real(0.5) * Fx[w]) * inv;
    uy[w] = (uy[w] + Real(0.5) * Fy[w]) * inv;
    uz[w] = (uz[w] + Real(0.5) * Fz[w]) * inv;
    usq[w] = Real(1.5) * (ux[w] * ux[w] + uy[w] * uy[w] + uz[w] * uz[w]);
  }
  if (rhoOut) {
    VEL_LANES { rhoOut[w] = rho[w]; uxOut[w] = ux[w]; uyOut[w] = uy[w]; uzOut[w] = uz[w]; }
  }

  // Non-equilibrium stress: needed by the eddy viscosity and the regularization.
  // The regularized models; the recursive one adds third-order terms.
  constexpr bool regularized = M == CollisionModel::Regularized || M == CollisionModel::RecursiveRegularized;
  constexpr bool recursive = M == CollisionModel::RecursiveRegularized;
  constexpr bool needPi = LES || regularized;
  Real pxx[W], pyy[W], pzz[W], pxy[W], pxz[W], pyz[W];
  if constexpr (needPi) {
    // Pi^neq = sum c c (f - w) - c_s^2 drho I - rho u u: the second moment of
    // the stored deviations minus that of the (second-order) equilibrium,
    // with adds only instead of an equilibrium per direction.
    VEL_LANES { pxx[w] = 0; pyy[w] = 0; pzz[w] = 0; pxy[w] = 0; pxz[w] = 0; pyz[w] = 0; }
    staticFor<Q>([&]<int i>() {
      constexpr Real cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2];
      if constexpr (cx != 0 || cy != 0 || cz != 0) {
        VEL_LANES {
          if constexpr (cx != 0) pxx[w] += f[i][w];
          if constexpr (cy != 0) pyy[w] += f[i][w];
          if constexpr (cz != 0) pzz[w] += f[i][w];
          if constexpr (cx * cy != 0) pxy[w] += (cx * cy) * f[i][w];
          if constexpr (cx * cz != 0) pxz[w] += (cx * cz) * f[i][w];
          if constexpr (cy * cz != 0) pyz[w] += (cy * cz) * f[i][w];
        }
      }
    });
    VEL_LANES {
      const Real iso = Real(1.0 / 3) * drho[w];
      pxx[w] -= iso + rho[w] * ux[w] * ux[w];
      pyy[w] -= iso + rho[w] * uy[w] * uy[w];
      pzz[w] -= iso + rho[w] * uz[w] * uz[w];
      pxy[w] -= rho[w] * ux[w] * uy[w];
      pxz[w] -= rho[w] * ux[w] * uz[w];
      pyz[w] -= rho[w] * uy[w] * uz[w];
    }
    // Guo forcing adds -(u F + F u)/2 to Pi^neq, which is removed here.
    if constexpr (Forced) {
      VEL_LANES {
        pxx[w] += ux[w] * Fx[w];
        pyy[w] += uy[w] * Fy[w];
        pzz[w] += uz[w] * Fz[w];
        pxy[w] += Real(0.5) * (ux[w] * Fy[w] + uy[w] * Fx[w]);
        pxz[w] += Real(0.5) * (ux[w] * Fz[w] + uz[w] * Fx[w]);
        pyz[w] += Real(0.5) * (uy[w] * Fz[w] + uz[w] * Fy[w]);
      }
    }
  }

  // lesScale (wall-damped LES, les/wall_damping.hpp): per cell (l / C_s dx)^2,
  // the squared ratio of the damped to the Smagorinsky length; null: undamped.
  [[maybe_unused]] Real lesF[W];
  if constexpr (LES) {
    if (lesScale) { VEL_LANES lesF[w] = k.lesFactor * lesScale[w]; }
    else { VEL_LANES lesF[w] = k.lesFactor; }
  }
  Real om[W], omm[W];
  VEL_LANES {
    if constexpr (LES) {
      const Real pi2 = pxx[w] * pxx[w] + pyy[w] * pyy[w] + pzz[w] * pzz[w] +
                       Real(2) * (pxy[w] * pxy[w] + pxz[w] * pxz[w] + pyz[w] * pyz[w]);
      const Real tauEff = Real(0.5) * (k.tau + std::sqrt(k.tau * k.tau + lesF[w] * std::sqrt(pi2) / rho[w]));
      om[w] = Real(1) / tauEff;
      if constexpr (M == CollisionModel::TRT) omm[w] = Real(1) / (k.magic / (tauEff - Real(0.5)) + Real(0.5));
    } else {
      om[w] = k.omega;
      omm[w] = k.omegaMinus;
    }
  }

  if constexpr (M == CollisionModel::TRT) {
    // Each pair (i, opp i) is relaxed together: the symmetric part with
    // omega+, the antisymmetric with omega-; i runs over one member of each
    // pair so both results are written in place without a temporary.
    staticFor<Q>([&]<int i>() {
      constexpr int o = L::opposite[i];
      if constexpr (i <= o) {
        constexpr Real cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2];
        constexpr Real wi = L::w[i];
        VEL_LANES {
          const Real cu = directionDot<cx, cy, cz>(ux[w], uy[w], uz[w]);
          const Real eqP = wi * (drho[w] + rho[w] * (Real(4.5) * cu * cu - usq[w]));
          const Real eqM = wi * rho[w] * Real(3) * cu;
          const Real fP = Real(0.5) * (f[i][w] + f[o][w]);
          const Real fM = Real(0.5) * (f[i][w] - f[o][w]);
          Real dP = -om[w] * (fP - eqP);
          Real dM = -omm[w] * (fM - eqM);
          if constexpr (Forced) {
            const Real cF = directionDot<cx, cy, cz>(Fx[w], Fy[w], Fz[w]);
            const Real uF = ux[w] * Fx[w] + uy[w] * Fy[w] + uz[w] * Fz[w];
            dP += (Real(1) - Real(0.5) * om[w]) * wi * (Real(9) * cu * cF - Real(3) * uF);
            dM += (Real(1) - Real(0.5) * omm[w]) * wi * Real(3) * cF;
          }
          if constexpr (i == o) {
            f[i][w] += dP;
          } else {
            f[i][w] += dP + dM;
            f[o][w] += dP - dM;
          }
        }
      }
    });
  } else {
    // Own bulk rate: the trace T of Pi^neq (and the isotropic part of the
    // Guo term's u F + F u) relaxes with omegaBulk instead of om, i.e.
    // (1 - om) Q:Pi + (om - omegaBulk) (T/3) Q:I with Q:I = |c|^2 - 1 (zero
    // on the axis links); the forcing term alike with (1 - omega/2). Off,
    // bulk is 0 and adds exact zeros.
    [[maybe_unused]] Real bulk[W];
    if constexpr (regularized) {
      if (k.bulkOwn) {
        VEL_LANES {
          Real t = pxx[w] + pyy[w] + pzz[w];
          if constexpr (Forced) t += ux[w] * Fx[w] + uy[w] * Fy[w] + uz[w] * Fz[w];
          bulk[w] = Real(1.5) * (om[w] - k.omegaBulk) * t;
        }
      } else {
        VEL_LANES bulk[w] = 0;
      }
    }
    // Recursive: the third-order coefficients of equilibrium (rho u u u)
    // and rebuilt non-equilibrium (a3 = u a2 + u a2 + u a2 with a2 the
    // post-collision stress (1 - om) Pi, at the shear rate also for its
    // trace), as sums and differences per pair (hermite3).
    [[maybe_unused]] Real a3p[3][W], a3m[3][W], a3xyz[W];
    if constexpr (recursive) {
      VEL_LANES {
        const Real r = Real(1) - om[w];
        const Real qxx = r * pxx[w], qyy = r * pyy[w], qzz = r * pzz[w];
        const Real qxy = r * pxy[w], qxz = r * pxz[w], qyz = r * pyz[w];
        const Real X = ux[w], Y = uy[w], Z = uz[w], R = rho[w];
        const Real xxy = R * X * X * Y + Real(2) * X * qxy + Y * qxx;
        const Real yzz = R * Y * Z * Z + Real(2) * Z * qyz + Y * qzz;
        const Real xzz = R * X * Z * Z + Real(2) * Z * qxz + X * qzz;
        const Real xyy = R * X * Y * Y + Real(2) * Y * qxy + X * qyy;
        const Real yyz = R * Y * Y * Z + Real(2) * Y * qyz + Z * qyy;
        const Real xxz = R * X * X * Z + Real(2) * X * qxz + Z * qxx;
        a3p[0][w] = xxy + yzz;
        a3m[0][w] = xxy - yzz;
        a3p[1][w] = xzz + xyy;
        a3m[1][w] = xzz - xyy;
        a3p[2][w] = yyz + xxz;
        a3m[2][w] = yyz - xxz;
        a3xyz[w] = R * X * Y * Z + X * qyz + Y * qxz + Z * qxy;
      }
    }
    staticFor<Q>([&]<int i>() {
      constexpr Real cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2];
      constexpr Real wi = L::w[i];
      constexpr Real trace = cx * cx + cy * cy + cz * cz - 1;  // Q_i : I
      VEL_LANES {
        const Real cu = directionDot<cx, cy, cz>(ux[w], uy[w], uz[w]);
        const Real feq = wi * (drho[w] + rho[w] * (Real(3) * cu + Real(4.5) * cu * cu - usq[w]));
        Real v;
        if constexpr (regularized) {
          const Real qpi = (cx * cx - Real(1.0 / 3)) * pxx[w] + (cy * cy - Real(1.0 / 3)) * pyy[w] +
                           (cz * cz - Real(1.0 / 3)) * pzz[w] +
                           Real(2) * directionDot<cx * cy, cx * cz, cy * cz>(pxy[w], pxz[w], pyz[w]);
          v = feq + (Real(1) - om[w]) * Real(4.5) * wi * qpi;
          if constexpr (trace != 0) v += (wi * trace) * bulk[w];
          if constexpr (recursive) {
            // The projection w_i H_i a / |H|^2 onto each polynomial (its
            // norm on this lattice), so the rebuilt moments are exact.
            constexpr Real h0p = Real(hermite3::value<L>(i, 0, 1) / hermite3::norm<L>(0, 1));
            constexpr Real h0m = Real(hermite3::value<L>(i, 0, -1) / hermite3::norm<L>(0, -1));
            constexpr Real h1p = Real(hermite3::value<L>(i, 1, 1) / hermite3::norm<L>(1, 1));
            constexpr Real h1m = Real(hermite3::value<L>(i, 1, -1) / hermite3::norm<L>(1, -1));
            constexpr Real h2p = Real(hermite3::value<L>(i, 2, 1) / hermite3::norm<L>(2, 1));
            constexpr Real h2m = Real(hermite3::value<L>(i, 2, -1) / hermite3::norm<L>(2, -1));
            if constexpr (h0p != 0) v += (wi * h0p) * a3p[0][w];
            if constexpr (h0m != 0) v += (wi * h0m) * a3m[0][w];
            if constexpr (h1p != 0) v += (wi * h1p) * a3p[1][w];
            if constexpr (h1m != 0) v += (wi * h1m) * a3m[1][w];
            if constexpr (h2p != 0) v += (wi * h2p) * a3p[2][w];
            if constexpr (h2m != 0) v += (wi * h2m) * a3m[2][w];
            if constexpr (hermite3::normXyz<L>() > 0 && cx * cy * cz != 0)
              v += Real(wi * cx * cy * cz / hermite3::normXyz<L>()) * a3xyz[w];
          }
        } else {
          v = f[i][w] - om[w] * (f[i][w] - feq);
        }
        if constexpr (Forced) {
          const Real cF = directionDot<cx, cy, cz>(Fx[w], Fy[w], Fz[w]);
          const Real uF = ux[w] * Fx[w] + uy[w] * Fy[w] + uz[w] * Fz[w];
          v += (Real(1) - Real(0.5) * om[w]) * wi * (Real(3) * (cF - uF) + Real(9) * cu * cF);
        }
        f[i][w] = v;
      }
    });
  }
}

#undef VEL_LANES

}  // namespace velarium::lbm
