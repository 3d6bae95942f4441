#include "lbm/solver/case_fluid.hpp"

#include "lbm/les/wall_damping.hpp"
#include "lbm/solver/case_geometry.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

namespace velarium::lbm {

template <class L, class Real>
CaseFluid<L, Real>::CaseFluid(const FluidCase& c, MPI_Comm comm)
    : case_(c),
      units_(c.units()),
      obstacles_(c.obstacles, c.min, units_.dx()),
      domain_(spec(c), comm, [&](const std::array<int, 3>& b) { return blockHasFluid(c, obstacles_, b); }),
      fluid_(domain_, c.collision, caseGeometry(c, obstacles_)),
      links_(fluid_, obstacles_),
      sponge_(makeSponge(c, units_, fluid_)),
      inlet_(makeInletLayer(c, fluid_)),
      grounds_(makeWallFunctions(c, units_, fluid_)) {
  applyWallDamping(fluid_, c, obstacles_);
  const auto u0 = c.initialVelocity;
  const Units& units = units_;
  fluid_.initialize([&](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    for (int k = 0; k < 3; ++k) u[k] = units.velocityToLattice(u0[k]);
  });
  resetForces();
}

template <class L, class Real>
bool CaseFluid<L, Real>::hasBodyForce() const {
  return case_.bodyForce[0] != 0 || case_.bodyForce[1] != 0 || case_.bodyForce[2] != 0;
}

template <class L, class Real>
void CaseFluid<L, Real>::resetForces() {
  if (!hasBodyForce()) {
    fluid_.clearForces();
    return;
  }
  const std::size_t cells = fluid_.shape().cells;
  for (std::size_t b = 0; b < fluid_.blocks().size(); ++b) {
    Real* F = fluid_.force(int(b));
    for (int k = 0; k < 3; ++k)
      std::fill(F + k * cells, F + (k + 1) * cells, Real(units_.forceDensityToLattice(case_.bodyForce[k])));
  }
}

template <class L, class Real>
void CaseFluid<L, Real>::step(const typename Fluid<L, Real>::StepHooks& extra) {
  sponge_.prepare(fluid_);
  typename Fluid<L, Real>::StepHooks hooks = extra;
  hooks.beforeNaturalChunk = [this, &extra](int lb, std::size_t chunk, Real* f, int cells) {
    inlet_.applyChunk(fluid_, lb, chunk, f);
    for (const auto& g : grounds_) g.applyChunk(lb, chunk, f);
    sponge_.applyChunk(fluid_, lb, chunk, f);
    if (extra.beforeNaturalChunk) extra.beforeNaturalChunk(lb, chunk, f, cells);
  };
  fluid_.step(hooks);
  links_.apply(fluid_);
}

template <class L, class Real>
std::vector<ObstacleLoadSI> CaseFluid<L, Real>::obstacleLoads() const {
  std::vector<ObstacleLoadSI> out;
  const auto loads = links_.meanLoads(domain_.comm());
  for (std::size_t k = 0; k < loads.size(); ++k) {
    ObstacleLoadSI l;
    l.name = obstacles_.obstacles()[k].name;
    for (int a = 0; a < 3; ++a) {
      l.force[a] = units_.forceToSI(loads[k].force[a]);
      l.moment[a] = units_.forceToSI(loads[k].moment[a]);  // lever arms are already in m
    }
    out.push_back(l);
  }
  return out;
}

template <class L, class Real>
FieldSnapshot CaseFluid<L, Real>::fields() const {
  FieldSnapshot s;
  const int n = fluid_.shape().n;
  const std::size_t per = std::size_t(n) * n * n;
  const auto& blocks = fluid_.blocks();
  s.pressure.reserve(per * blocks.size());
  s.velocity.reserve(3 * per * blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const auto m = fluid_.macroscopic(int(b));
    for (std::size_t k = 0; k < per; ++k) {
      s.pressure.push_back(units_.pressureToSI(m.rho[k]));
      s.velocity.push_back(units_.velocityToSI(m.ux[k]));
      s.velocity.push_back(units_.velocityToSI(m.uy[k]));
      s.velocity.push_back(units_.velocityToSI(m.uz[k]));
    }
    for (int z = 1; z <= n; ++z)
      for (int y = 1; y <= n; ++y)
        for (int x = 1; x <= n; ++x) s.cellType.push_back(blocks[b].type[fluid_.shape().index(x, y, z)]);
    s.origins.push_back({case_.min[0] + blocks[b].coord[0] * n * units_.dx(),
                         case_.min[1] + blocks[b].coord[1] * n * units_.dx(),
                         case_.min[2] + blocks[b].coord[2] * n * units_.dx()});
  }
  return s;
}

template <class L, class Real>
std::array<double, 4> CaseFluid<L, Real>::probe(const std::array<double, 3>& x) const {
  std::array<long, 3> cell{};
  for (int a = 0; a < 3; ++a)
    cell[a] = std::min<long>(case_.cells[a] - 1, std::max<long>(0, long(std::floor((x[a] - case_.min[a]) / units_.dx()))));
  const int n = fluid_.shape().n;
  std::array<double, 4> v{0, 0, 0, 0};
  const auto& blocks = fluid_.blocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const auto& c = blocks[b].coord;
    if (cell[0] / n != c[0] || cell[1] / n != c[1] || cell[2] / n != c[2]) continue;
    const auto m = fluid_.macroscopic(int(b));
    const std::size_t k = (std::size_t(cell[2] % n) * n + cell[1] % n) * n + cell[0] % n;
    v = {units_.velocityToSI(m.ux[k]), units_.velocityToSI(m.uy[k]), units_.velocityToSI(m.uz[k]),
         units_.pressureToSI(m.rho[k])};
  }
  std::array<double, 4> g{};
  MPI_Allreduce(v.data(), g.data(), 4, MPI_DOUBLE, MPI_SUM, domain_.comm());
  return g;
}

template <class L, class Real>
double CaseFluid<L, Real>::maxLatticeSpeed() const {
  double worst = 0;
  bool finite = true;
  for (std::size_t b = 0; b < fluid_.blocks().size(); ++b) {
    const auto m = fluid_.macroscopic(int(b));
    for (std::size_t k = 0; k < m.ux.size(); ++k) {
      const double s = m.ux[k] * m.ux[k] + m.uy[k] * m.uy[k] + m.uz[k] * m.uz[k];
      if (!std::isfinite(s) || !std::isfinite(m.rho[k])) finite = false;
      else worst = std::max(worst, s);
    }
  }
  double local[2] = {std::sqrt(worst), finite ? 0.0 : 1.0}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, domain_.comm());
  return global[1] > 0 ? std::numeric_limits<double>::quiet_NaN() : global[0];
}

template <class L, class Real>
void CaseFluid<L, Real>::save(io::CheckpointWriter& out) const {
  std::vector<std::int64_t> ids;
  std::vector<Real> pops, bnd;
  const std::size_t cells = fluid_.shape().cells;
  for (const auto& b : fluid_.blocks()) {
    ids.push_back(b.globalId);
    pops.insert(pops.end(), b.f.data(), b.f.data() + b.f.size());
    if (b.boundary.empty()) bnd.insert(bnd.end(), 4 * cells, Real(0));
    else bnd.insert(bnd.end(), b.boundary.data(), b.boundary.data() + b.boundary.size());
  }
  out.blockIds(ids);
  out.blocks<Real>("fluid_populations", std::span<const Real>(pops), {std::uint64_t(L::Q * cells)});
  out.blocks<Real>("fluid_boundary", std::span<const Real>(bnd), {std::uint64_t(4 * cells)});
  const std::vector<std::int64_t> t{fluid_.time()};
  out.replicated<std::int64_t>("fluid_time_step", std::span<const std::int64_t>(t));
}

template <class L, class Real>
void CaseFluid<L, Real>::load(const io::CheckpointReader& in) {
  std::vector<std::int64_t> ids;
  for (const auto& b : fluid_.blocks()) ids.push_back(b.globalId);
  const auto pops = in.blocks<Real>("fluid_populations", ids);
  const auto bnd = in.blocks<Real>("fluid_boundary", ids);
  const std::size_t cells = fluid_.shape().cells;
  if (pops.size() != ids.size() * L::Q * cells)
    throw std::runtime_error("checkpoint was written with another lattice, precision or block size");
  auto& blocks = fluid_.blocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    std::copy(pops.begin() + b * L::Q * cells, pops.begin() + (b + 1) * L::Q * cells, blocks[b].f.data());
    if (!blocks[b].boundary.empty())
      std::copy(bnd.begin() + b * 4 * cells, bnd.begin() + (b + 1) * 4 * cells, blocks[b].boundary.data());
  }
  fluid_.setTime(in.replicated<std::int64_t>("fluid_time_step").at(0));
  links_.refresh(fluid_);  // multi-reflection walls keep a per-link state taken from the populations
}

template <class L, class Real>
DomainSpec CaseFluid<L, Real>::spec(const FluidCase& c) {
  DomainSpec s;
  s.blockSize = c.blockSize;
  for (int a = 0; a < 3; ++a) {
    s.blocks[a] = c.cells[a] / c.blockSize;
    s.periodic[a] = c.faces[2 * a].type == FaceType::Periodic;
  }
  return s;
}

// Velocity faces with synthetic turbulence impose it on their first fluid
// layer (the link-wise inlet alone filters it, see inflow/inlet_layer.hpp).
template <class L, class Real>
InletLayer<L, Real> CaseFluid<L, Real>::makeInletLayer(const FluidCase& c, Fluid<L, Real>& fluid) {
  std::vector<int> faces;
  for (int f = 0; f < 6; ++f)
    if (c.faces[f].type == FaceType::Velocity && c.faces[f].turbulence.enabled()) faces.push_back(f);
  return InletLayer<L, Real>(fluid, faces);
}

// Wall faces with the log-law wall function (ground/log_law_wall.hpp).
template <class L, class Real>
std::vector<LogLawWall<L, Real>> CaseFluid<L, Real>::makeWallFunctions(const FluidCase& c, const Units& units,
                                                                        Fluid<L, Real>& fluid) {
  std::vector<LogLawWall<L, Real>> out;
  for (int f = 0; f < 6; ++f)
    if (c.faces[f].type == FaceType::Wall && c.faces[f].wallFunction)
      out.emplace_back(fluid, f, c.faces[f].wind.roughnessLength / units.dx());
  return out;
}

template <class L, class Real>
SpongeLayer<L, Real> CaseFluid<L, Real>::makeSponge(const FluidCase& c, const Units& units, Fluid<L, Real>& fluid) {
  std::vector<SpongeFace> faces;
  double rho = 1;
  int inletFace = -1;
  for (int f = 0; f < 6; ++f) {
    if (c.faces[f].spongeThickness <= 0) continue;
    faces.push_back({f, int(std::lround(c.faces[f].spongeThickness / units.dx())), c.faces[f].spongeStrength});
    rho = units.pressureToLatticeDensity(c.faces[f].pressure);
    if (c.faces[f ^ 1].type == FaceType::Velocity) inletFace = f ^ 1;
  }
  if (faces.empty()) return SpongeLayer<L, Real>(fluid, {}, 1.0, {}, false);
  // The target is the inlet's mean state: without its synthetic turbulence.
  FluidCase mean = c;
  for (auto& f : mean.faces) f.turbulence = TurbulenceSpec{};
  const Geometry g = caseGeometry(mean);
  typename SpongeLayer<L, Real>::InletValue inlet;
  if (inletFace >= 0)
    inlet = [g, inletFace, cells = c.cells](const std::array<long, 3>& cell, long t, std::array<double, 3>& u) {
      std::array<long, 3> at = cell;
      at[inletFace / 2] = inletFace % 2 ? cells[inletFace / 2] : -1;
      double rho = 1;
      g.boundaryValue(at, t, u, rho);
      return true;
    };
  return SpongeLayer<L, Real>(fluid, faces, rho, inlet, g.timeDependent, inletFace >= 0 ? inletFace / 2 : -1);
}

template <class L, class Real>
void CaseFluid<L, Real>::snapshot() {
  snapshot_.capture(fluid_);
}

template <class L, class Real>
void CaseFluid<L, Real>::restore() {
  if (!snapshot_.valid()) throw std::logic_error("FluidSolver::restore() without a snapshot()");
  snapshot_.restore(fluid_);
  links_.refresh(fluid_);
}

template class CaseFluid<D3Q19, double>;
template class CaseFluid<D3Q19, float>;
template class CaseFluid<D3Q27, double>;
template class CaseFluid<D3Q27, float>;

}  // namespace velarium::lbm
