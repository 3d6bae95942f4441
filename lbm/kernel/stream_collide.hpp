#pragma once
// In-place streaming with the AA pattern (Bailey et al. 2009): an even step
// reads and writes each cell's own populations (swapped to the opposite
// slots); an odd step reads from and writes to the neighbours. Each value is
// read once and written once per update at the same address, so a sweep moves
// 2*Q*sizeof(Real) bytes per cell and needs no second lattice.
//
// Boundaries are link-wise rules applied in the odd step only: a link whose
// far end is not fluid is redirected into the cell's own opposite slot, which
// is free because its usual writer is that non-fluid cell.
//   Wall      f_ib = f_i                               (halfway bounce-back)
//   Velocity  f_ib = f_i - 6 w_i (c_i . u_b)           (moving wall / inlet, rho_0 = 1)
//   Pressure  f_ib = -f_i + 2 w_i [rho_b (1 + 4.5 (c_i.u)^2 - 1.5 u^2) - 1]  (anti-bounce-back)
//   Slip      f_m(i) = f_i, m(i) = c_i with the components normal to the face
//             reversed (specular reflection, returned to the same cell: zero
//             shear stress, exact for flow parallel to a flat face). The pair
//             (i, m(i)) is used only when the mirrored link ends in a cell of
//             the same slip type; otherwise (edges where the faces of two
//             types meet) the link bounces back, so every slot keeps one writer:
//             with the velocity of the velocity cell the mirrored link ends
//             in, if it does (an inlet edge: a plain bounce-back there held
//             the cell's tangential velocity at rest, and the top row behind
//             an inlet under a slip top ran 20 % slow, lbm/validation/README.md).
// SIMD chunks of a row that hold fluid cells take the vectorized bulk path;
// their fluid cells' links to non-fluid neighbours are handled around it
// (boundary_links.hpp), and a chunk cut by an obstacle stores only its fluid
// lanes (updateMaskedChunk).
#include <algorithm>

#include "lbm/block.hpp"
#include "lbm/chunk_ranges.hpp"
#include "lbm/kernel/collide.hpp"

namespace velarium::lbm {

template <class L>
constexpr std::ptrdiff_t linkOffset(const BlockShape& s, int i) {
  return s.offset(L::c[i][0], L::c[i][1], L::c[i][2]);
}

// Boundary arrays: for Velocity cells (ux,uy,uz) is the wall velocity, for
// Pressure cells rho is the prescribed density; fluid cells next to a
// pressure boundary keep their own last velocity there for the rule above.
template <class Real>
struct BoundaryView {
  Real *ux = nullptr, *uy = nullptr, *uz = nullptr, *rho = nullptr;
  BoundaryView() = default;
  BoundaryView(Block<Real>& b, std::size_t cells) {
    if (b.boundary.empty()) return;
    ux = b.boundary.data();
    uy = ux + cells;
    uz = uy + cells;
    rho = uz + cells;
  }
};

// Incoming populations of one cell, for either parity, with boundary rules.
template <class L, class Real, bool Odd>
inline void loadCell(const Block<Real>& b, const BlockShape& s, std::ptrdiff_t x, Real* f,
                     const BoundaryView<Real>& bv) {
  const std::size_t cells = s.cells;
  staticFor<L::Q>([&]<int i>() {
    constexpr int o = L::opposite[i];
    if constexpr (!Odd) {
      f[i] = b.pop(i, cells)[x];
    } else {
      const std::ptrdiff_t src = x - linkOffset<L>(s, i);
      switch (CellType(b.type[src])) {
        case CellType::Fluid: f[i] = b.pop(o, cells)[src]; break;
        case CellType::Wall: f[i] = b.pop(i, cells)[x]; break;
        case CellType::Velocity: {
          const Real cu = Real(L::c[i][0]) * bv.ux[src] + Real(L::c[i][1]) * bv.uy[src] + Real(L::c[i][2]) * bv.uz[src];
          f[i] = b.pop(i, cells)[x] + Real(6 * L::w[i]) * cu;
          break;
        }
        case CellType::Pressure: {
          const Real ux = bv.ux[x], uy = bv.uy[x], uz = bv.uz[x];
          const Real cu = Real(L::c[i][0]) * ux + Real(L::c[i][1]) * uy + Real(L::c[i][2]) * uz;
          const Real usq = ux * ux + uy * uy + uz * uz;
          f[i] = -b.pop(i, cells)[x] +
                 Real(2 * L::w[i]) * (bv.rho[src] * (Real(1) + Real(4.5) * cu * cu - Real(1.5) * usq) - Real(1));
          break;
        }
        default: {  // slip: f_i is what x sent along its mirror k, stored in slot opp(k)
          const std::uint8_t t = b.type[src];
          const int k = L::mirror[t & 7][i];
          const std::ptrdiff_t partner = x + s.offset(L::c[k][0], L::c[k][1], L::c[k][2]);
          if (b.type[partner] == t) {
            f[i] = b.pop(L::opposite[k], cells)[x];
          } else if (CellType(b.type[partner]) == CellType::Velocity) {
            const Real cu = Real(L::c[i][0]) * bv.ux[partner] + Real(L::c[i][1]) * bv.uy[partner] +
                            Real(L::c[i][2]) * bv.uz[partner];
            f[i] = b.pop(i, cells)[x] + Real(6 * L::w[i]) * cu;
          } else {
            f[i] = b.pop(i, cells)[x];
          }
          break;
        }
      }
    }
  });
}

template <class L, class Real, bool Odd>
inline void storeCell(Block<Real>& b, const BlockShape& s, std::ptrdiff_t x, const Real* f,
                      const BoundaryView<Real>& bv, Real ux, Real uy, Real uz) {
  const std::size_t cells = s.cells;
  staticFor<L::Q>([&]<int i>() {
    constexpr int o = L::opposite[i];
    if constexpr (!Odd) {
      b.pop(o, cells)[x] = f[i];
    } else {
      const std::ptrdiff_t dst = x + linkOffset<L>(s, i);
      switch (CellType(b.type[dst])) {
        case CellType::Fluid: b.pop(i, cells)[dst] = f[i]; break;
        case CellType::Wall: b.pop(o, cells)[x] = f[i]; break;
        case CellType::Velocity: {
          const Real cu = Real(L::c[i][0]) * bv.ux[dst] + Real(L::c[i][1]) * bv.uy[dst] + Real(L::c[i][2]) * bv.uz[dst];
          b.pop(o, cells)[x] = f[i] - Real(6 * L::w[i]) * cu;
          break;
        }
        case CellType::Pressure: {
          const Real cu = Real(L::c[i][0]) * ux + Real(L::c[i][1]) * uy + Real(L::c[i][2]) * uz;
          const Real usq = ux * ux + uy * uy + uz * uz;
          b.pop(o, cells)[x] =
              -f[i] + Real(2 * L::w[i]) * (bv.rho[dst] * (Real(1) + Real(4.5) * cu * cu - Real(1.5) * usq) - Real(1));
          break;
        }
        default: {  // slip: reflected into the mirror's slot, read back next step
          const std::uint8_t t = b.type[dst];
          const int k = L::mirror[t & 7][i];
          const std::ptrdiff_t partner = x - s.offset(L::c[k][0], L::c[k][1], L::c[k][2]);
          if (b.type[partner] == t) {
            b.pop(k, cells)[x] = f[i];
          } else if (CellType(b.type[partner]) == CellType::Velocity) {
            const Real cu = Real(L::c[i][0]) * bv.ux[partner] + Real(L::c[i][1]) * bv.uy[partner] +
                            Real(L::c[i][2]) * bv.uz[partner];
            b.pop(o, cells)[x] = f[i] - Real(6 * L::w[i]) * cu;
          } else {
            b.pop(o, cells)[x] = f[i];
          }
          break;
        }
      }
    }
  });
}

// One cell of a row's remainder (n not a multiple of the chunk) through the
// link rules: its populations gathered through the rules, collided as a
// one-lane chunk, and scattered back through the rules, keeping its
// velocity for a neighbouring pressure boundary. A non-fluid cell is left
// as it is. Not inlined: such cells are rare, and the bulk loop of
// updatePlane stays as small as before.
template <class L, class Real, CollisionModel M, bool LES, bool Forced, bool Odd>
__attribute__((noinline)) void updateRuleCell(Block<Real>& b, const BlockShape& s, const KernelConstants<Real>& k,
                                              std::ptrdiff_t cell, const Real* fx, const Real* fy, const Real* fz,
                                              const Real* ls, const BoundaryView<Real>& bv) {
  constexpr int Q = L::Q;
  if (CellType(b.type[cell]) != CellType::Fluid) return;
  Real fl[Q];
  loadCell<L, Real, Odd>(b, s, cell, fl, bv);
  Real f[Q][1];
  for (int i = 0; i < Q; ++i) f[i][0] = fl[i];
  Real rho[1], ux[1], uy[1], uz[1];
  collideChunk<L, Real, 1, M, LES, Forced>(f, Forced ? fx + cell : nullptr, Forced ? fy + cell : nullptr,
                                           Forced ? fz + cell : nullptr, k, rho, ux, uy, uz,
                                           ls ? ls + cell : nullptr);
  for (int i = 0; i < Q; ++i) fl[i] = f[i][0];
  storeCell<L, Real, Odd>(b, s, cell, fl, bv, ux[0], uy[0], uz[0]);
  if (bv.ux) { bv.ux[cell] = ux[0]; bv.uy[cell] = uy[0]; bv.uz[cell] = uz[0]; }
}

// A SIMD chunk that holds both fluid and non-fluid cells (cut by an obstacle
// surface), on the vector path: all lanes are loaded and collided as in the
// bulk, the fluid lanes' links to non-fluid cells being edge links
// (boundary_links.hpp) like a bulk chunk's, and only the fluid lanes are
// stored. A non-fluid lane's values are never stored, so whatever its slots
// hold stays inside it. (Through the scalar rules, loadCell/storeCell per
// link, these chunks cost about 0.03 of the wind-tunnel bench's bulk time.)
// Not inlined, so the bulk loop of updatePlane stays as small as before.
template <class L, class Real, CollisionModel M, bool LES, bool Forced, bool Odd>
__attribute__((noinline)) void updateMaskedChunk(Block<Real>& b, const BlockShape& s, const KernelConstants<Real>& k,
                                                 std::ptrdiff_t base, const Real* fx, const Real* fy, const Real* fz,
                                                 const Real* ls) {
  constexpr int Q = L::Q;
  constexpr int W = simdLanes<Real>();
  const std::size_t cells = s.cells;
  bool fluid[W];
  for (int w = 0; w < W; ++w) fluid[w] = CellType(b.type[base + w]) == CellType::Fluid;
  Real f[Q][W];
  staticFor<Q>([&]<int i>() {
    const Real* src = Odd ? b.pop(L::opposite[i], cells) + base - linkOffset<L>(s, i) : b.pop(i, cells) + base;
    for (int w = 0; w < W; ++w) f[i][w] = src[w];
  });
  collideChunk<L, Real, W, M, LES, Forced>(f, Forced ? fx + base : nullptr, Forced ? fy + base : nullptr,
                                           Forced ? fz + base : nullptr, k, nullptr, nullptr, nullptr, nullptr,
                                           ls ? ls + base : nullptr);
  staticFor<Q>([&]<int i>() {
    Real* dst = Odd ? b.pop(i, cells) + base + linkOffset<L>(s, i) : b.pop(L::opposite[i], cells) + base;
    for (int w = 0; w < W; ++w)
      if (fluid[w]) dst[w] = f[i][w];
  });
}

// Updates all interior rows of plane z of one block. In an even step,
// `chunkPass` (or null) is called for each chunk marked in b.hookedChunk:
// on the vector path with the chunk the kernel has loaded, on the scalar path
// with a copy of it written back before its cells are collided (in an even
// step each cell's own slots are all the kernel reads, so either is the same
// as changing the populations before the step).
template <class L, class Real, CollisionModel M, bool LES, bool Forced, bool Odd>
__attribute__((flatten)) void updatePlane(Block<Real>& b, const BlockShape& s, const KernelConstants<Real>& k, int z,
                                          const ChunkPass<Real>* chunkPass = nullptr, int localBlock = 0) {
  constexpr int Q = L::Q;
  constexpr int W = simdLanes<Real>();
  const std::size_t cells = s.cells;
  const int n = s.n;
  const int perRow = (n + W - 1) / W;
  const std::uint8_t* hooked = !Odd && chunkPass && !b.hookedChunk.empty() ? b.hookedChunk.data() : nullptr;
  Real* __restrict pops[Q];
  for (int i = 0; i < Q; ++i) pops[i] = b.pop(i, cells);
  const Real* fx = Forced ? b.force.data() : nullptr;
  const Real* fy = Forced ? fx + cells : nullptr;
  const Real* fz = Forced ? fy + cells : nullptr;
  BoundaryView<Real> bv(b, cells);
  const Real* ls = LES && !b.lesScale.empty() ? b.lesScale.data() : nullptr;  // wall-damped LES

  // The forced kernel prefetches every stream two lines ahead: its chunk is
  // about 130 instructions longer (Guo term, three force loads), so fewer
  // chunks' loads are in flight and the hardware prefetcher alone left it
  // 18 % slower than the unforced one on 32^3 blocks (`velarium bench
  // --forced`; with the prefetch 8 %). The unforced kernel does without:
  // on 64^3 blocks the prefetches cost it 6-8 %.
  [[maybe_unused]] constexpr int kForcedPrefetch = 2 * W;
  const int chunks = n / W;
  for (int y = 1; y <= n; ++y) {
    const std::ptrdiff_t row = s.index(1, y, z);
    const std::uint8_t* bulk = b.bulkChunk.data() + (std::size_t(z - 1) * n + (y - 1)) * chunks;
    const std::size_t rowChunk = (std::size_t(z - 1) * n + std::size_t(y - 1)) * std::size_t(perRow);
    for (int x = 0; x < n; ++x) {
      const bool hookedChunk = hooked && x % W == 0 && hooked[rowChunk + std::size_t(x / W)];
      if (x % W == 0 && x / W < chunks && bulk[x / W] == 1) {
        const std::ptrdiff_t base = row + x;
        Real f[Q][W];
        staticFor<Q>([&]<int i>() {
          const Real* __restrict src = Odd ? pops[L::opposite[i]] + base - linkOffset<L>(s, i) : pops[i] + base;
          if constexpr (Forced) __builtin_prefetch(src + kForcedPrefetch, 1, 3);
#pragma GCC ivdep
          for (int w = 0; w < W; ++w) f[i][w] = src[w];
        });
        if constexpr (Forced) {
          __builtin_prefetch(fx + base + kForcedPrefetch, 0, 3);
          __builtin_prefetch(fy + base + kForcedPrefetch, 0, 3);
          __builtin_prefetch(fz + base + kForcedPrefetch, 0, 3);
        }
        if (hookedChunk) {
          // Through a copy: f's address must not escape, or the compiler
          // keeps f in memory for every chunk (the bulk kernel ran at half speed).
          alignas(64) Real g[Q * W];
          for (int i = 0; i < Q; ++i)
            for (int w = 0; w < W; ++w) g[i * W + w] = f[i][w];
          (*chunkPass)(localBlock, rowChunk + std::size_t(x / W), g, W);
          for (int i = 0; i < Q; ++i)
            for (int w = 0; w < W; ++w) f[i][w] = g[i * W + w];
        }
        collideChunk<L, Real, W, M, LES, Forced>(f, Forced ? fx + base : nullptr, Forced ? fy + base : nullptr,
                                                 Forced ? fz + base : nullptr, k, nullptr, nullptr, nullptr,
                                                 nullptr, ls ? ls + base : nullptr);
        staticFor<Q>([&]<int i>() {
          Real* __restrict dst = Odd ? pops[i] + base + linkOffset<L>(s, i) : pops[L::opposite[i]] + base;
#pragma GCC ivdep
          for (int w = 0; w < W; ++w) dst[w] = f[i][w];
        });
        x += W - 1;
        continue;
      }
      if (hookedChunk) {
        const std::size_t chunk = rowChunk + std::size_t(x / W);
        onChunkInMemory<Q>(b, s, ChunkLayout(s, W), chunk,
                           [&](Real* f, int width) { (*chunkPass)(localBlock, chunk, f, width); });
      }
      if (x % W == 0 && x / W < chunks) {
        if (bulk[x / W]) updateMaskedChunk<L, Real, M, LES, Forced, Odd>(b, s, k, row + x, fx, fy, fz, ls);
        x += W - 1;
        continue;
      }
      // Cell by cell in the remainder of the row.
      updateRuleCell<L, Real, M, LES, Forced, Odd>(b, s, k, row + x, fx, fy, fz, ls, bv);
    }
  }
}

}  // namespace velarium::lbm
