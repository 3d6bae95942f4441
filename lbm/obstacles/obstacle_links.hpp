#pragma once
// Curved obstacle walls and their loads, as a pass over a precomputed list
// of the links that cross an obstacle surface, run after each fluid step
// (kernel + ghost exchange), so blocks without obstacles pay nothing.
//
// The kernel has already bounced every such link back halfway. This pass
// replaces that value by a linear interpolated bounce-back at the true
// wall, with q the wall fraction of the link from the signed distance
// (i points from fluid cell x into the wall, o = opposite i, * post-collision):
//   Bouzidi, Firdaouss & Lallemand (2001, Phys. Fluids 13, 3452), the default:
//     q <  1/2: f_o(x, t+1) = 2q f_i*(x) + (1 - 2q) f_i*(x - c_i)
//     q >= 1/2: f_o(x, t+1) = f_i*(x)/(2q) + (2q - 1)/(2q) f_o*(x)
//   central linear interpolation, CLI (Ginzburg & d'Humieres 2003, Phys.
//   Rev. E 68, 066614; Obstacle::central):
//     f_o(x, t+1) = f_i*(x) + (1 - 2q)/(1 + 2q) (f_i*(x - c_i) - f_o*(x))
//   multi-reflection, MR1 (Ginzburg & d'Humieres 2003; Obstacle::multireflection):
//     f_o(x, t+1) = f_i*(x) + k1 (f_i*(x - c_i) - f_o*(x))
//                 + k2 (f_i*(x - 2c_i) - f_o*(x - c_i)) + beta n_i^-(x),
//     k1 = (1 - 2q - 2q^2)/(1 + q)^2, k2 = q^2/(1 + q)^2, with the
//     post-collision correction beta n_i^-: n_i^- the odd non-equilibrium
//     part of x's populations before the collision, (f_i^- - f~_i^-)/lambda-,
//     and beta = -16 L-/((4 L- + 3)(1 + q)^2), L- = 1/lambda- - 1/2. This
//     beta makes the steady TRT force-driven Poiseuille flow exact (1e-12) for
//     every q, tau and Lambda: it was fitted and its closed form found on a
//     D2Q9 model of that flow, and the off-grid Poiseuille validation checks
//     it in 3D. It needs two fluid cells behind x (else CLI) and x's odd part
//     before the collision, kept per link from the previous pass (refresh()
//     takes it from the populations). Not for LES or the regularized
//     collision, whose odd rate is not fixed.
// Bouzidi and CLI are exact for a linear shear profile at any q and are halfway
// bounce-back at q = 1/2. Measured (lbm/validation/README.md): CLI's steady
// TRT solution does not depend on tau at fixed Lambda (interpolated-wall
// Poiseuille, to 1e-12; Bouzidi's does) and it is closer on Schaefer-Turek
// 2D-1 (D = 19.5 cells, tau = 0.7: c_L -15 % instead of -22 %, c_D -0.04 %
// instead of -0.22 %); but its -kappa f_o*(x) term feeds a link's own
// outgoing population back with a gain kappa |1 - omega-|, near 1 when
// q -> 0 and the odd rate omega- is near 0 (TRT at tau -> 1/2) or near 2
// (BGK, regularized), and at Re = 100 (TRT, tau = 0.531) its lift was
// noisy. Bouzidi stays the default for the high-Re cases.
// After a step of the AA pattern these post-collision values sit at:
//   f_i*(x)        slot o of x (the halfway bounce-back the kernel wrote)
//   f_i*(x - c_i)  natural: slot i of x;       swapped: slot o of x - c_i
//   f_o*(x)        natural: slot o of x - c_i; swapped: slot i of x
// Links whose cell x - c_i is not fluid keep halfway bounce-back (q = 1/2).
//
// The force on the obstacle is the momentum exchanged over its links,
// sum c_i (f_i*(x) + f_o(x, t+1)) (Ladd 1994; Mei et al. 2002 for curved
// walls), from the populations' deviations from the rest weights, i.e.
// relative to the reference pressure; the moment takes each link's force at
// its wall point.
#include "lbm/fluid.hpp"
#include "lbm/for_each_fluid_cell.hpp"
#include "lbm/lattice.hpp"
#include "lbm/obstacles/obstacle_set.hpp"

#include <mpi.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace velarium::lbm {

// Lattice units: momentum per step.
struct ObstacleLoad {
  std::array<double, 3> force{0, 0, 0};
  std::array<double, 3> moment{0, 0, 0};  // about the obstacle's momentAbout, lever arm in m
};

template <class L, class Real>
class ObstacleLinks {
 public:
  ObstacleLinks(const Fluid<L, Real>& fluid, const ObstacleSet& obstacles);

  // After every Fluid::step().
  void apply(Fluid<L, Real>& fluid);
  // After the populations were replaced (snapshot restored, checkpoint
  // loaded): the multi-reflection links take x's odd part from them.
  void refresh(const Fluid<L, Real>& fluid);
  std::size_t size() const;
  // Load of each obstacle in the last step, summed over the ranks (collective).
  std::vector<ObstacleLoad> loads(MPI_Comm comm) const;
  // The same, mean of the last two steps (the AA parities).
  std::vector<ObstacleLoad> meanLoads(MPI_Comm comm) const;

 private:
  struct Link {
    std::int64_t cell;      // x
    std::int64_t upstream;  // x - c_i
    // Multi-reflection reads x - c_i and x - 2c_i in the blocks that own them
    // (the second may lie beyond the ghost layer): local block and cell index.
    std::int32_t ownerBlock1, ownerBlock2;
    std::int64_t ownerCell1, ownerCell2;
    double q;  // double: multi-reflection is exact to round-off
    bool central;           // CLI instead of Bouzidi
    bool multireflection;   // MR1 instead of CLI or Bouzidi
    std::uint8_t dir;       // i
    std::uint16_t obstacle;
    std::array<float, 3> arm;  // wall point - momentAbout, m
  };
  std::vector<std::vector<Link>> links_;  // per local block
  // Multi-reflection: per link, (f_i - f_o)/2 at x as the next collision
  // will find it.
  std::vector<std::vector<Real>> odd_;
  double oddRate_ = 1;  // lambda- of the collision
  std::vector<ObstacleLoad> last_, previous_;
};

template <class L, class Real>
ObstacleLinks<L, Real>::ObstacleLinks(const Fluid<L, Real>& fluid, const ObstacleSet& obstacles) {
  const auto& s = fluid.shape();
  const double dx = obstacles.dx();
  last_.assign(obstacles.obstacles().size(), {});
  previous_ = last_;
  const Domain& domain = fluid.domain();
  std::vector<int> localOfGlobal(domain.allBlocks().size(), -1);
  for (std::size_t k = 0; k < domain.localBlocks().size(); ++k) localOfGlobal[domain.localBlocks()[k]] = int(k);
  int currentBlock = 0;
  // The local block and cell index of global cell g (at most one block away
  // from block coordinate from), if it is allocated on this rank.
  auto owner = [&](const std::array<int, 3>& from, const std::array<long, 3>& g, std::int32_t& block,
                   std::int64_t& cell) {
    std::array<int, 3> dir{};
    for (int a = 0; a < 3; ++a) {
      const long bc = g[a] >= 0 ? g[a] / s.n : -((-g[a] + s.n - 1) / s.n);
      dir[a] = int(bc - from[a]);
    }
    int local = currentBlock;
    if (dir != std::array<int, 3>{0, 0, 0}) {
      const auto nb = domain.neighbor(from, dir);
      local = nb ? localOfGlobal[*nb] : -1;
    }
    if (local < 0) return false;
    const auto w = domain.wrap(g);
    block = local;
    cell = s.index(int(w[0] % s.n) + 1, int(w[1] % s.n) + 1, int(w[2] % s.n) + 1);
    return true;
  };
  for (const auto& b : fluid.blocks()) {
    currentBlock = int(&b - fluid.blocks().data());
    std::vector<Link> list;
    forEachFluidCell(b, s, [&](std::ptrdiff_t idx, const std::array<long, 3>& g) {
          const auto here = obstacles.centre(g);
          for (int i = 1; i < L::Q; ++i) {
            const auto off = s.offset(L::c[i][0], L::c[i][1], L::c[i][2]);
            if (CellType(b.type[idx + off]) != CellType::Wall) continue;
            const std::array<double, 3> there{here[0] + L::c[i][0] * dx, here[1] + L::c[i][1] * dx,
                                              here[2] + L::c[i][2] * dx};
            const int k = obstacles.insideAt(there);
            if (k < 0) continue;  // a domain wall, not an obstacle
            const Obstacle& o = obstacles.obstacles()[k];
            double q = obstacles.wallFraction(k, here, there);
            if (!o.interpolated || CellType(b.type[idx - off]) != CellType::Fluid) q = 0.5;
            Link l;
            l.cell = idx;
            // Halfway links read their own cell (weight 0), never a non-fluid one.
            l.upstream = q == 0.5 ? idx : idx - off;
            l.q = q;
            l.central = o.central;
            // Multi-reflection needs x - c_i and x - 2c_i fluid and on this
            // rank; else CLI (so across a rank boundary the result depends
            // on the decomposition; within a rank it does not).
            l.ownerBlock1 = l.ownerBlock2 = -1;
            l.ownerCell1 = l.ownerCell2 = 0;
            l.multireflection =
                o.multireflection && q != 0.5 &&
                owner(b.coord, {g[0] - L::c[i][0], g[1] - L::c[i][1], g[2] - L::c[i][2]}, l.ownerBlock1, l.ownerCell1) &&
                owner(b.coord, {g[0] - 2 * L::c[i][0], g[1] - 2 * L::c[i][1], g[2] - 2 * L::c[i][2]}, l.ownerBlock2,
                      l.ownerCell2) &&
                CellType(fluid.blocks()[l.ownerBlock2].type[l.ownerCell2]) == CellType::Fluid;
            if (o.multireflection && !l.multireflection) l.central = true;
            l.dir = std::uint8_t(i);
            l.obstacle = std::uint16_t(k);
            for (int a = 0; a < 3; ++a) l.arm[a] = float(here[a] + q * L::c[i][a] * dx - o.momentAbout[a]);
            list.push_back(l);
          }
        });
    odd_.emplace_back(list.size(), Real(0));
    links_.push_back(std::move(list));
  }
  const CollisionParams& cp = fluid.collision();
  oddRate_ = cp.model == CollisionModel::TRT ? 1.0 / (cp.magic / (cp.tau - 0.5) + 0.5) : 1.0 / cp.tau;
  bool anyMultireflection = false;
  for (const auto& o : obstacles.obstacles()) anyMultireflection |= o.multireflection;
  if (anyMultireflection && (cp.les || cp.model == CollisionModel::Regularized))
    throw std::invalid_argument(
        "multi-reflection obstacle walls need the BGK or TRT collision without LES (their odd relaxation rate is "
        "fixed); use wall: central or interpolated");
  refresh(fluid);
}

template <class L, class Real>
void ObstacleLinks<L, Real>::refresh(const Fluid<L, Real>& fluid) {
  const std::size_t cells = fluid.shape().cells;
  const bool natural = fluid.natural();
  const auto& blocks = fluid.blocks();
  for (std::size_t lb = 0; lb < blocks.size(); ++lb) {
    const Real* f = blocks[lb].f.data();
    for (std::size_t k = 0; k < links_[lb].size(); ++k) {
      const Link& l = links_[lb][k];
      if (!l.multireflection) continue;
      const int i = l.dir, o = L::opposite[i];
      // What the next collision at x reads: f_i from x - c_i, f_o from the wall (x's slot o).
      const Real in = natural ? f[std::size_t(i) * cells + l.cell]
                              : blocks[l.ownerBlock1].f.data()[std::size_t(o) * cells + l.ownerCell1];
      odd_[lb][k] = Real(0.5) * (in - f[std::size_t(o) * cells + l.cell]);
    }
  }
}

template <class L, class Real>
void ObstacleLinks<L, Real>::apply(Fluid<L, Real>& fluid) {
  const std::size_t cells = fluid.shape().cells;
  const bool natural = fluid.natural();
  previous_ = last_;
  for (auto& l : last_) l = {};
  auto& blocks = fluid.blocks();
  const Real lambdaOdd = Real(oddRate_);
  const double oddMagic = 1.0 / oddRate_ - 0.5;  // L- = tau- - 1/2
  const Real betaOdd = Real(-16 * oddMagic / (4 * oddMagic + 3));
  for (std::size_t lb = 0; lb < blocks.size(); ++lb) {
    Real* f = blocks[lb].f.data();
    const Real* force = blocks[lb].force.empty() ? nullptr : blocks[lb].force.data();
    // The links' slots, read cold after the step: fetched 8 links ahead so
    // the misses overlap.
    const std::vector<Link>& blockLinks = links_[lb];
    constexpr std::size_t ahead = 8;
    for (std::size_t k = 0; k < blockLinks.size(); ++k) {
      if (k + ahead < blockLinks.size()) {
        const Link& n = blockLinks[k + ahead];
        __builtin_prefetch(f + std::size_t(L::opposite[n.dir]) * cells + n.cell, 1);
        __builtin_prefetch(f + std::size_t(n.dir) * cells + n.cell, 0);
        __builtin_prefetch(f + std::size_t(L::opposite[n.dir]) * cells + n.upstream, 0);
      }
      const Link& l = blockLinks[k];
      const int i = l.dir, o = L::opposite[i];
      Real* slotI = f + std::size_t(i) * cells;
      Real* slotO = f + std::size_t(o) * cells;
      const Real a = slotO[l.cell];
      const Real q = Real(l.q);
      const Real upstream = natural ? slotI[l.cell] : slotO[l.upstream];  // f_i*(x - c_i)
      const Real back = natural ? slotO[l.upstream] : slotI[l.cell];      // f_o*(x)
      Real v;
      if (l.multireflection) {
        const Real* f1 = blocks[l.ownerBlock1].f.data();
        const Real* f2 = blocks[l.ownerBlock2].f.data();
        const std::size_t si = std::size_t(i) * cells, so = std::size_t(o) * cells;
        // The owners' cells hold the same values as this block's ghosts after the exchange.
        const Real upstream1 = natural ? slotI[l.cell] : f1[so + l.ownerCell1];                      // f_i*(x - c_i)
        const Real back1 = natural ? f1[so + l.ownerCell1] : slotI[l.cell];                          // f_o*(x)
        const Real upstream2 = natural ? f1[si + l.ownerCell1] : f2[so + l.ownerCell2];              // f_i*(x - 2c_i)
        const Real backUp = natural ? f2[so + l.ownerCell2] : f1[si + l.ownerCell1];                 // f_o*(x - c_i)
        const Real p = Real(1) + q;
        const Real k1 = (Real(1) - Real(2) * q - Real(2) * q * q) / (p * p), k2 = q * q / (p * p);
        v = a + k1 * (upstream1 - back1) + k2 * (upstream2 - backUp);
        Real& odd = odd_[lb][k];
        // n_i^- = (f_i^- - f~_i^- + (1 - lambda-/2) S_i^-)/lambda-, with Guo's odd source S_i^- = 3 w_i c_i.F.
        Real source = 0;
        if (force)
          source = Real(3 * L::w[i]) * (Real(L::c[i][0]) * force[l.cell] + Real(L::c[i][1]) * force[cells + l.cell] +
                                        Real(L::c[i][2]) * force[2 * cells + l.cell]);
        const Real nonEqOdd = (odd - Real(0.5) * (a - back1) + (Real(1) - Real(0.5) * lambdaOdd) * source) / lambdaOdd;
        v += betaOdd / (p * p) * nonEqOdd;
        odd = Real(0.5) * (upstream1 - v);
      } else if (l.central) v = a + (Real(1) - Real(2) * q) / (Real(1) + Real(2) * q) * (upstream - back);
      else if (q < Real(0.5)) v = Real(2) * q * a + (Real(1) - Real(2) * q) * upstream;
      else v = (a + (Real(2) * q - Real(1)) * back) / (Real(2) * q);
      slotO[l.cell] = v;
      const double m = double(a) + double(v);
      ObstacleLoad& load = last_[l.obstacle];
      const double F[3] = {L::c[i][0] * m, L::c[i][1] * m, L::c[i][2] * m};
      for (int k = 0; k < 3; ++k) load.force[k] += F[k];
      load.moment[0] += l.arm[1] * F[2] - l.arm[2] * F[1];
      load.moment[1] += l.arm[2] * F[0] - l.arm[0] * F[2];
      load.moment[2] += l.arm[0] * F[1] - l.arm[1] * F[0];
    }
  }
}

template <class L, class Real>
std::size_t ObstacleLinks<L, Real>::size() const {
  std::size_t n = 0;
  for (const auto& l : links_) n += l.size();
  return n;
}

namespace detail {
inline std::vector<ObstacleLoad> sumLoads(const std::vector<ObstacleLoad>& local, MPI_Comm comm) {
  std::vector<double> buf;
  for (const auto& l : local) {
    buf.insert(buf.end(), l.force.begin(), l.force.end());
    buf.insert(buf.end(), l.moment.begin(), l.moment.end());
  }
  MPI_Allreduce(MPI_IN_PLACE, buf.data(), int(buf.size()), MPI_DOUBLE, MPI_SUM, comm);
  std::vector<ObstacleLoad> out(local.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      out[k].force[a] = buf[6 * k + a];
      out[k].moment[a] = buf[6 * k + 3 + a];
    }
  return out;
}
}  // namespace detail

template <class L, class Real>
std::vector<ObstacleLoad> ObstacleLinks<L, Real>::loads(MPI_Comm comm) const {
  return detail::sumLoads(last_, comm);
}

template <class L, class Real>
std::vector<ObstacleLoad> ObstacleLinks<L, Real>::meanLoads(MPI_Comm comm) const {
  std::vector<ObstacleLoad> mean(last_.size());
  for (std::size_t k = 0; k < mean.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      mean[k].force[a] = 0.5 * (last_[k].force[a] + previous_[k].force[a]);
      mean[k].moment[a] = 0.5 * (last_[k].moment[a] + previous_[k].moment[a]);
    }
  return detail::sumLoads(mean, comm);
}

}  // namespace velarium::lbm
