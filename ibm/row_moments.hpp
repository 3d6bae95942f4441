#pragma once
// The moments of the cells a forcing touches, one stencil row at a time:
// density and momentum (j = sum c f + F/2) per cell, summed in a fixed
// order so that every path (cell by cell, row sums during the step or after
// it, one part or two) gives the same bits. Used by Forcing (forcing.cpp)
// only; templates, hence a header.
#include "ibm/stencils.hpp"
#include "lbm/fluid.hpp"
#include "lbm/kernel/stream_collide.hpp"
#include "lbm/lattice.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace velarium::ibm::detail {

// The populations of cell (x, y, z) of a block that its next read takes from
// outside the block's interior (source x - c_i there; the ghost layer, final
// only after the step's exchange). Every path sums a cell's populations in
// one order that depends on the cell alone: these last, each part in index
// order, so a cell's moments do not depend on the row it sits in (a
// layout with a margin gives the same bits as one without).
template <class L>
std::uint32_t cellGhostMask(const lbm::BlockShape& shape, int x, int y, int z) {
  const int n = shape.n;
  auto outside = [n](int v) { return v < 1 || v > n; };
  std::uint32_t m = 0;
  for (int i = 0; i < L::Q; ++i)
    if (outside(x - L::c[i][0]) || outside(y - L::c[i][1]) || outside(z - L::c[i][2])) m |= 1u << i;
  return m;
}
template <class L>
std::uint32_t cellGhostMask(const lbm::BlockShape& shape, std::ptrdiff_t idx) {
  const auto [x, y, z] = shape.coordinates(idx);
  return cellGhostMask<L>(shape, x, y, z);
}
// That of a row's cells off the block's x faces (its y, z ghosts only).
template <class L>
std::uint32_t rowGhostMask(const lbm::BlockShape& shape, const Stencils::Row& row) {
  const auto c = shape.coordinates(row.index);
  return cellGhostMask<L>(shape, std::min(2, shape.n), c[1], c[2]);
}

// Raw sums of one cell (rho = 1 + sum f, sum c f; no force), its populations
// read as the next step will read them (as Fluid::macroscopic does), in the
// cell's order (cellGhostMask).
template <class L, class Real>
std::array<double, 4> cellSums(lbm::Block<Real>& b, const lbm::BlockShape& shape, std::ptrdiff_t idx, bool oddNext) {
  lbm::BoundaryView<Real> bv(b, shape.cells);
  Real f[L::Q];
  if (oddNext) lbm::loadCell<L, Real, true>(b, shape, idx, f, bv);
  else lbm::loadCell<L, Real, false>(b, shape, idx, f, bv);
  const std::uint32_t last = cellGhostMask<L>(shape, idx);
  double r = 1, jx = 0, jy = 0, jz = 0;
  for (unsigned part = 0; part < 2; ++part)
    for (int i = 0; i < L::Q; ++i) {
      if (((last >> i) & 1u) != part) continue;
      r += f[i];
      jx += L::c[i][0] * double(f[i]);
      jy += L::c[i][1] * double(f[i]);
      jz += L::c[i][2] * double(f[i]);
    }
  return {r, jx, jy, jz};
}

// Density and momentum j = sum c f + F/2 of one cell (cellSums and the half
// force). `force`, if given, replaces the block's force entries of the cell
// (equal to them).
template <class L, class Real>
std::array<double, 4> densityMomentum(lbm::Block<Real>& b, const lbm::BlockShape& shape, std::ptrdiff_t idx,
                                      bool oddNext, const std::array<Real, 3>* force = nullptr) {
  auto [r, jx, jy, jz] = cellSums<L, Real>(b, shape, idx, oddNext);
  if (force) {
    jx += 0.5 * double((*force)[0]);
    jy += 0.5 * double((*force)[1]);
    jz += 0.5 * double((*force)[2]);
  } else if (!b.force.empty()) {
    jx += 0.5 * double(b.force[idx]);
    jy += 0.5 * double(b.force[shape.cells + idx]);
    jz += 0.5 * double(b.force[2 * shape.cells + idx]);
  }
  return {r, jx, jy, jz};
}

// Four consecutive values as doubles.
template <class Real>
inline simd::v4 load4(const Real* p) {
  if constexpr (sizeof(Real) == sizeof(double)) return simd::load(p);
  else return simd::v4{double(p[0]), double(p[1]), double(p[2]), double(p[3])};
}

// The same for a row of `len` cells from idx whose neighbours are all fluid
// (no boundary rules), in two parts: rowSums reads each population as one
// contiguous run per row, four cells at a time in registers, and stores
// rho and the populations' momentum; rowFinish adds the half force and
// divides. Sums in the order of densityMomentum (r = 1 + f0 + f1 ...; a zero
// velocity component adds nothing, -1 subtracts; lane-wise IEEE; storing a
// double between the parts changes nothing), so the result is bitwise the
// same whichever path a cell takes, and whether the sums were taken during
// the step (stepHooks) or after it.
// body.operator()<i>() for i in I..., inlined: with lbm::staticFor GCC left
// the unrolled population loop of rowSums as a call that kept the four
// accumulators in memory (a store-to-load chain per population: a row's
// sums took several times their arithmetic).
template <class Body, int... I>
[[gnu::always_inline]] inline void unrolled(Body& body, std::integer_sequence<int, I...>) {
  (body.template operator()<I>(), ...);
}

// Part -1: all populations. A row next to a block's y or z face (see
// faceMask) is summed in two parts, the same on every path: Part 0 starts
// the sums with the populations whose bit in `deferred` is 0 (final once
// the planes around the row are swept: taken during the step), Part 1 adds
// the others (from the ghost layer, final after the step's exchange) to
// the stored partial sums.
template <class L, class Real, bool OddNext, int Part = -1>
void rowSums(const lbm::Block<Real>& b, const lbm::BlockShape& shape, std::ptrdiff_t idx, int len, double* jx_,
             double* jy_, double* jz_, double* rho, std::uint32_t deferred = 0) {
  const std::size_t cells = shape.cells;
  auto pop = [&]<int i>(int x) __attribute__((always_inline)) {
    return OddNext ? b.pop(L::opposite[i], cells) + (idx + x - lbm::linkOffset<L>(shape, i)) : b.pop(i, cells) + idx + x;
  };
  // Four cells from x; lanes >= n (the tail, n < 4) read the populations of
  // the cells after the row (they exist: interior rows have ghosts around)
  // and are not stored.
  auto chunk = [&](int x, int n) __attribute__((always_inline)) {
    simd::v4 r = {1, 1, 1, 1}, jx = {0, 0, 0, 0}, jy = jx, jz = jx;
    if constexpr (Part == 1) {
      for (int l = 0; l < n; ++l) {
        r[l] = rho[x + l];
        jx[l] = jx_[x + l];
        jy[l] = jy_[x + l];
        jz[l] = jz_[x + l];
      }
    }
    auto add = [&]<int i>() __attribute__((always_inline)) {
      if constexpr (Part >= 0)
        if (((deferred >> i) & 1u) != unsigned(Part)) return;
      const simd::v4 v = load4(pop.template operator()<i>(x));
      constexpr int cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2];
      r += v;
      if constexpr (cx > 0) jx += v;
      if constexpr (cx < 0) jx -= v;
      if constexpr (cy > 0) jy += v;
      if constexpr (cy < 0) jy -= v;
      if constexpr (cz > 0) jz += v;
      if constexpr (cz < 0) jz -= v;
    };
    unrolled(add, std::make_integer_sequence<int, L::Q>{});
    if (n == 4) {
      simd::store(jx_ + x, jx);
      simd::store(jy_ + x, jy);
      simd::store(jz_ + x, jz);
      simd::store(rho + x, r);
      return;
    }
    for (int l = 0; l < n; ++l) {
      jx_[x + l] = jx[l];
      jy_[x + l] = jy[l];
      jz_[x + l] = jz[l];
      rho[x + l] = r[l];
    }
  };
  int x = 0;
  for (; x + 4 <= len; x += 4) chunk(x, 4);
  if (x < len) chunk(x, len - x);
}

// The populations of a row's cells that come from the ghost layer (source
// x - c_i outside the block), if the row touches the block's y or z faces
// only (x inside 2..n-1, the same set for all its cells) and is interior;
// 0 for any other row (summed in one part as before).
template <class L>
std::uint32_t faceMask(const lbm::BlockShape& shape, const Stencils::Row& row) {
  if (!row.interior || row.awayFromFaces) return 0;
  const int x0 = shape.coordinates(row.index)[0];
  if (x0 < 2 || x0 + row.length - 1 > shape.n - 1) return 0;
  return rowGhostMask<L>(shape, row);
}

// In place: the momentum in ux, uy, uz becomes u = (j + F / 2) / rho, and
// rinv2 = 1 / (2 rho). The row's force: component c of cell x at
// F[c * comp + x * Step] (the block's arrays: comp = cells, Step 1; a saved
// copy: comp 1, Step 3), or none.
template <class Real, int Step>
void rowFinish(int len, double* ux, double* uy, double* uz, const double* rho, double* rinv2, const Real* F,
               std::size_t comp) {
  auto chunk = [&](int x, int n) {
    simd::v4 r = {1, 1, 1, 1}, jx = {0, 0, 0, 0}, jy = jx, jz = jx;
    if (n == 4) {
      r = simd::load(rho + x);
      jx = simd::load(ux + x);
      jy = simd::load(uy + x);
      jz = simd::load(uz + x);
    } else {
      for (int l = 0; l < n; ++l) {
        r[l] = rho[x + l];
        jx[l] = ux[x + l];
        jy[l] = uy[x + l];
        jz[l] = uz[x + l];
      }
    }
    if (F) {
      const Real* f = F + x * Step;
      if (Step == 1 && n == 4) {
        jx += 0.5 * load4(f);
        jy += 0.5 * load4(f + comp);
        jz += 0.5 * load4(f + 2 * comp);
      } else {
        simd::v4 gx = {0, 0, 0, 0}, gy = gx, gz = gx;
        for (int l = 0; l < n; ++l) {
          gx[l] = double(f[l * Step]);
          gy[l] = double(f[comp + l * Step]);
          gz[l] = double(f[2 * comp + l * Step]);
        }
        jx += 0.5 * gx;
        jy += 0.5 * gy;
        jz += 0.5 * gz;
      }
    }
    const simd::v4 vx = jx / r, vy = jy / r, vz = jz / r, v2 = 1 / (2 * r);
    if (n == 4) {
      simd::store(ux + x, vx);
      simd::store(uy + x, vy);
      simd::store(uz + x, vz);
      simd::store(rinv2 + x, v2);
      return;
    }
    for (int l = 0; l < n; ++l) {
      ux[x + l] = vx[l];
      uy[x + l] = vy[l];
      uz[x + l] = vz[l];
      rinv2[x + l] = v2[l];
    }
  };
  int x = 0;
  for (; x + 4 <= len; x += 4) chunk(x, 4);
  if (x < len) chunk(x, len - x);
}

}  // namespace velarium::ibm::detail
