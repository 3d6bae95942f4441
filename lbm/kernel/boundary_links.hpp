#pragma once
// Boundary rules for cells on the vector path. A chunk whose cells are all
// fluid is streamed and collided in SIMD even when its neighbours hold
// walls, inlets, outlets, slip or obstacle cells (the faces of a wind
// tunnel, the first and last cell of every row at an inlet or outlet). The
// chunk code reads and writes the non-fluid neighbours' slots as if they
// were fluid; two passes around the odd kernel of each plane (over the
// links [first, last) of its cells) make that exact, with the same link
// rules as loadCell/storeCell (stream_collide.hpp):
//   before: each incoming f_o of x from a non-fluid cell is computed by the
//           rule and put into the slot the chunk reads (slot i of x + c_i);
//   after:  each outgoing f_i the chunk wrote into slot i of x + c_i is
//           redirected by the rule into x's own slot(s) (opposite or mirror).
// Even steps touch only a cell's own slots and need neither. Pressure
// outlets use the cell velocity from the previous odd step (the scalar path
// keeps it every step). Links come in runs of consecutive cells (EdgeLink),
// so a face along x (sides, top, ground) is a few vector loops per row.
#include "lbm/block.hpp"
#include "lbm/kernel/stream_collide.hpp"

#include <span>

namespace velarium::lbm {

template <class L, class Real>
void fillEdgeLinks(Block<Real>& b, const BlockShape& s, std::size_t first, std::size_t last) {
  const std::size_t cells = s.cells;
  BoundaryView<Real> bv(b, cells);
  auto pop = [&](int i) { return b.pop(i, cells); };
  // The slots a link reads and writes are scattered over Q arrays and three
  // planes (at an inlet or outlet face one link per run): fetched a few
  // links ahead, so the misses overlap instead of queueing (the kernel reads
  // those lines next; perf had the fill's stores waiting). Prefetching the
  // boundary values too (inlet velocity, outlet density) gained nothing.
  constexpr std::size_t ahead = 8;
  for (std::size_t k = first; k < last; ++k) {
    if (k + ahead < last) {
      const EdgeLink& a = b.edgeLinks[k + ahead];
      __builtin_prefetch(pop(a.dir) + a.far, 1);
      __builtin_prefetch(pop(L::opposite[a.dir]) + a.cell, 0);
    }
    const EdgeLink& l = b.edgeLinks[k];
    const int i = l.dir, o = L::opposite[i], len = l.length;
    const std::ptrdiff_t x = l.cell, far = l.far;
    Real* __restrict out = pop(i) + far;
    switch (CellType(l.type)) {
      case CellType::Fluid:
      case CellType::Wall: {
        const Real* in = pop(o) + x;
        for (int j = 0; j < len; ++j) out[j] = in[j];
        break;
      }
      case CellType::Velocity: {
        const Real* in = pop(o) + x;
        const Real *ux = bv.ux + far, *uy = bv.uy + far, *uz = bv.uz + far;
        for (int j = 0; j < len; ++j) {
          const Real cu = Real(L::c[o][0]) * ux[j] + Real(L::c[o][1]) * uy[j] + Real(L::c[o][2]) * uz[j];
          out[j] = in[j] + Real(6 * L::w[o]) * cu;
        }
        break;
      }
      case CellType::Pressure: {
        for (int j = 0; j < len; ++j) {
          const Real ux = bv.ux[x + j], uy = bv.uy[x + j], uz = bv.uz[x + j];
          const Real cu = Real(L::c[o][0]) * ux + Real(L::c[o][1]) * uy + Real(L::c[o][2]) * uz;
          const Real usq = ux * ux + uy * uy + uz * uz;
          out[j] = -pop(o)[x + j] +
                   Real(2 * L::w[o]) * (bv.rho[far + j] * (Real(1) + Real(4.5) * cu * cu - Real(1.5) * usq) - Real(1));
        }
        break;
      }
      default: {
        const int k = L::mirror[l.type & 7][o];
        const Real* in = pop((l.paired & 1) ? L::opposite[k] : o) + x;
        if (l.paired & 4) {  // inlet edge: bounce-back with the velocity cell's velocity (loadCell)
          const std::ptrdiff_t partner = x + s.offset(L::c[k][0], L::c[k][1], L::c[k][2]);
          const Real *vx = bv.ux + partner, *vy = bv.uy + partner, *vz = bv.uz + partner;
          for (int j = 0; j < len; ++j) {
            const Real cu = Real(L::c[o][0]) * vx[j] + Real(L::c[o][1]) * vy[j] + Real(L::c[o][2]) * vz[j];
            out[j] = in[j] + Real(6 * L::w[o]) * cu;
          }
          break;
        }
        for (int j = 0; j < len; ++j) out[j] = in[j];
        break;
      }
    }
  }
}

template <class L, class Real>
void redirectEdgeLinks(Block<Real>& b, const BlockShape& s, std::size_t first, std::size_t last) {
  const std::size_t cells = s.cells;
  BoundaryView<Real> bv(b, cells);
  auto pop = [&](int i) { return b.pop(i, cells); };
  const Real* F = b.force.empty() ? nullptr : b.force.data();
  std::ptrdiff_t velocityOf = -1;
  Real ux = 0, uy = 0, uz = 0;
  for (const EdgeLink& l : std::span(b.edgeLinks).subspan(first, last - first)) {
    const int i = l.dir, o = L::opposite[i], len = l.length;
    const std::ptrdiff_t x = l.cell, far = l.far;
    const Real* __restrict in = pop(i) + far;
    switch (CellType(l.type)) {
      case CellType::Fluid:
      case CellType::Wall: {
        Real* out = pop(o) + x;
        for (int j = 0; j < len; ++j) out[j] = in[j];
        break;
      }
      case CellType::Velocity: {
        Real* out = pop(o) + x;
        const Real *vx = bv.ux + far, *vy = bv.uy + far, *vz = bv.uz + far;
        for (int j = 0; j < len; ++j) {
          const Real cu = Real(L::c[i][0]) * vx[j] + Real(L::c[i][1]) * vy[j] + Real(L::c[i][2]) * vz[j];
          out[j] = in[j] - Real(6 * L::w[i]) * cu;
        }
        break;
      }
      case CellType::Pressure: {  // one link per entry (see EdgeLink)
        const Real val = in[0];
        if (velocityOf != x) {
          // The cell's velocity from its post-collision populations (momentum
          // is conserved by the collision, up to the force).
          Real rho = 1, jx = 0, jy = 0, jz = 0;
          for (int j = 0; j < L::Q; ++j) {
            const Real f = pop(j)[x + s.offset(L::c[j][0], L::c[j][1], L::c[j][2])];
            rho += f;
            jx += Real(L::c[j][0]) * f;
            jy += Real(L::c[j][1]) * f;
            jz += Real(L::c[j][2]) * f;
          }
          if (F) {
            jx -= Real(0.5) * F[x];
            jy -= Real(0.5) * F[cells + x];
            jz -= Real(0.5) * F[2 * cells + x];
          }
          ux = jx / rho;
          uy = jy / rho;
          uz = jz / rho;
          bv.ux[x] = ux;
          bv.uy[x] = uy;
          bv.uz[x] = uz;
          velocityOf = x;
        }
        const Real cu = Real(L::c[i][0]) * ux + Real(L::c[i][1]) * uy + Real(L::c[i][2]) * uz;
        const Real usq = ux * ux + uy * uy + uz * uz;
        pop(o)[x] = -val + Real(2 * L::w[i]) * (bv.rho[far] * (Real(1) + Real(4.5) * cu * cu - Real(1.5) * usq) - Real(1));
        break;
      }
      default: {
        const int k = L::mirror[l.type & 7][i];
        Real* out = pop((l.paired & 2) ? k : o) + x;
        if (l.paired & 8) {  // inlet edge (storeCell)
          const std::ptrdiff_t partner = x - s.offset(L::c[k][0], L::c[k][1], L::c[k][2]);
          const Real *vx = bv.ux + partner, *vy = bv.uy + partner, *vz = bv.uz + partner;
          for (int j = 0; j < len; ++j) {
            const Real cu = Real(L::c[i][0]) * vx[j] + Real(L::c[i][1]) * vy[j] + Real(L::c[i][2]) * vz[j];
            out[j] = in[j] - Real(6 * L::w[i]) * cu;
          }
          break;
        }
        for (int j = 0; j < len; ++j) out[j] = in[j];
        break;
      }
    }
  }
}

}  // namespace velarium::lbm
