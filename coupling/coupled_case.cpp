#include "coupling/coupled_case.hpp"

#include "coupling/immersed_fluid.hpp"
#include "coupling/membrane_structure.hpp"
#include "coupling/options/coupling_schema.hpp"
#include "coupling/relaxation/make_accelerator.hpp"
#include "ibm/checks.hpp"
#include "ibm/options/immersed_boundary_schema.hpp"
#include "ibm/output.hpp"
#include "ibm/pressure.hpp"
#include "io/case/text.hpp"
#include "io/input_error.hpp"
#include "lbm/options/fluid_schema.hpp"
#include "lbm/solver/case_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

namespace velarium::coupling {

namespace {

Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

// Reference node positions, 3 per node.
Eigen::VectorXd referenceOf(const membrane::Model& model) {
  Eigen::VectorXd r(model.dofCount());
  for (int n = 0; n < model.nodeCount(); ++n) r.segment<3>(3 * n) = model.reference()[n];
  return r;
}

// The prescribed motion of the reference surface (SI) as a displacement.
Eigen::VectorXd prescribedDisplacement(const ibm::PrescribedMotion& motion, const ibm::Surface& reference, double t) {
  const ibm::Surface moved = motion.at(reference, t);
  Eigen::VectorXd d(3 * Eigen::Index(moved.nodes.size()));
  for (std::size_t n = 0; n < moved.nodes.size(); ++n)
    for (int a = 0; a < 3; ++a) d[3 * Eigen::Index(n) + a] = moved.nodes[n][a] - reference.nodes[n][a];
  return d;
}

template <class L, class Real>
class CaseCoupling final : public CoupledSimulation {
 public:
  CaseCoupling(const io::Config& root, lbm::FluidCase fc, membrane::MembraneCase mc, ibm::ImmersedBoundaryCase ic,
               MPI_Comm comm)
      : structureCase_(std::move(mc)), ibCase_(std::move(ic)), fluid_(fc, comm) {
    const lbm::Units& units = fluid_.units();
    const membrane::Model& model = *structureCase_.model;
    const io::Config ib = root.section("immersed_boundary");

    // Window: a whole number of fluid steps (two without a coupling section,
    // so outputs fall on even steps).
    if (root.has("coupling")) {
      const CouplingCase cc = readCouplingCase(root);
      params_ = cc.params;
      relaxationParams_ = cc.relaxation;
      relaxation_ = cc.relaxation.type;
      const double k = params_.window / units.dt();
      steps_ = int(std::lround(k));
      if (steps_ < 1 || std::abs(k - steps_) > 1e-6 * k)
        root.section("coupling").fail("window", "is not a whole number of fluid time steps (fluid dt " +
                                                    std::to_string(units.dt()) + " s); make it a multiple of it");
    } else {
      if (!ibCase_.motion)
        root.section("immersed_boundary")
            .fail("a membrane that is solved needs a `coupling` section (or give immersed_boundary.motion for a "
                  "one-way run)");
      steps_ = 2;
      params_.window = 2 * units.dt();
      params_.scheme = Scheme::Explicit;
      relaxation_ = "none";
    }
    if (ibCase_.motion) {
      params_.scheme = Scheme::Explicit;
      relaxation_ = "prescribed";
    }

    // Markers on the FE mesh, in the fluid.
    ibm::Surface topology;
    topology.triangles = model.mesh().triangles;
    topology.quads = model.mesh().quads;
    if (topology.elements() == 0)
      root.section("membrane").fail("mesh", "has no membrane elements: the immersed boundary needs a surface");
    ImmersedFluidParams ip;
    ip.forcing = ibCase_.forcing;
    ip.markerSpacing = ibCase_.markerSpacing;
    const double dx = units.dx();
    reference_ = referenceOf(model);
    const std::array<double, 3> origin = fc.min;
    origin_ = origin;
    FluidStepHooks<L, Real> hooks{[this](const typename lbm::Fluid<L, Real>::StepHooks& h) { fluid_.step(h); },
                                  [this] { fluid_.resetForces(); }};
    immersed_.emplace(fluid_.lattice(), units, origin, reference_, topology, ip, hooks);
    checkInDomain(root, fc);
    const double offset = ibCase_.pressureOffset ? *ibCase_.pressureOffset / dx : 3.0;
    pressureUnit_ = units.density() * dx * dx / (units.dt() * units.dt());  // Pa per lattice pressure
    const double q = ibCase_.dynamicPressure
                         ? *ibCase_.dynamicPressure
                         : 0.5 * units.density() * std::pow(fc.unitsInput.referenceVelocity, 2);
    if (const double half = ibm::Kernel(ibCase_.forcing.kernel).halfWidth(); offset < half)
      ib.fail(ibCase_.pressureOffset ? "pressure_offset" : "kernel",
              "p+ and p- would be sampled " + io::formatReal(offset * dx) + " m (" + io::formatReal(offset) +
                  " cells) off the membrane, inside the " + ib.string("kernel") + " kernel's support (half-width " +
                  io::formatReal(half) + " cells): they would read the smeared jump; use pressure_offset >= " +
                  io::formatReal(half * dx) + " m");
    try {
      probe_.emplace(fluid_.domain(), ibCase_.forcing.kernel,
                     ibm::PressureParams{offset, q / pressureUnit_, ibCase_.referencePressure / pressureUnit_});
    } catch (const io::InputError& e) {
      ib.fail(ibCase_.pressureOffset ? "pressure_offset" : "kernel", e.what());
    }

    // Reference surface in SI for prescribed motion.
    referenceSurface_ = topology;
    for (int n = 0; n < model.nodeCount(); ++n)
      referenceSurface_.nodes.push_back({model.reference()[n].x(), model.reference()[n].y(), model.reference()[n].z()});

    load_ = Eigen::VectorXd::Zero(model.dofCount());
    if (ibCase_.motion) {
      displacement_ = prescribedDisplacement(*ibCase_.motion, referenceSurface_, 0);
      return;
    }
    const io::Config m = root.section("membrane");
    if (structureCase_.analysis != membrane::MembraneCase::Analysis::dynamics)
      m.fail("analysis", "a coupled run integrates the membrane in time: set membrane.analysis: dynamics");
    if (structureCase_.timeStep && std::abs(*structureCase_.timeStep - params_.window) > 1e-9 * params_.window)
      m.section("dynamics")
          .fail("time_step", "differs from coupling.window (" + std::to_string(params_.window) +
                                 " s): in a coupled run the structural step is the window; remove time_step");
    solver_.emplace(model, structureCase_.loads, structureCase_.dynamics);
    try {
      solver_->initialize();
    } catch (const membrane::SingularStructure& e) {
      m.fail("supports", e.what());
    }
    structureSide_.emplace(*solver_);
    accelerator_ = makeAccelerator(relaxationParams_);
    params_.massRatio = massRatio(units.density());
    loop_.emplace(*immersed_, *structureSide_, *accelerator_, params_);
  }

  WindowStats runWindow() override {
    if (loop_) {
      WindowStats st = loop_->runWindow();
      load_ = lastLoad();
      return st;
    }
    // One-way: the surface follows the prescribed motion exactly.
    WindowStats st;
    st.window = windows_;
    const double t0 = time_, t1 = time_ + params_.window;
    const Eigen::VectorXd d0 = prescribedDisplacement(*ibCase_.motion, referenceSurface_, t0);
    const Eigen::VectorXd d1 = prescribedDisplacement(*ibCase_.motion, referenceSurface_, t1);
    load_ = immersed_->advance(d0, d1, params_.window);
    if (!(immersed_->health() <= params_.healthLimit))
      throw CouplingFailure("the fluid diverged in window " + std::to_string(windows_) + " (t = " +
                            std::to_string(t1) + " s): largest lattice speed " + std::to_string(immersed_->health()) +
                            "; refine fluid.dx or lower fluid.mach, or slow the prescribed motion");
    displacement_ = d1;
    velocity_ = (d1 - d0) / params_.window;
    time_ = t1;
    ++windows_;
    ++total_;
    st.time = t1;
    st.iterations = 1;
    return st;
  }

  double time() const override { return loop_ ? loop_->time() : time_; }
  double window() const override { return params_.window; }
  int stepsPerWindow() const override { return steps_; }
  int windows() const override { return loop_ ? loop_->windows() : windows_; }
  long totalIterations() const override { return loop_ ? loop_->totalIterations() : total_; }
  bool prescribed() const override { return bool(ibCase_.motion); }
  const CouplingParams& params() const override { return params_; }
  const std::string& relaxation() const override { return relaxation_; }

  lbm::FluidSolver& fluid() override { return fluid_; }
  const membrane::MembraneCase& structure() const override { return structureCase_; }
  Eigen::VectorXd displacement() const override { return solver_ ? solver_->displacement() : displacement_; }
  Eigen::VectorXd velocity() const override {
    if (solver_) return solver_->velocity();
    return velocity_.size() ? velocity_ : Eigen::VectorXd::Zero(reference_.size());
  }
  const Eigen::VectorXd& interfaceLoad() const override { return load_; }
  int markers() const override { return immersed_->markers().size(); }
  double lastSlip() const override { return fluid_.units().velocityToSI(immersed_->lastForcing().slipMax); }

  SurfaceLoads surfaceLoads() override {
    const ibm::TwoSidedPressure p = probe_->measure(fluid_.lattice(), immersed_->markers());
    const ibm::OutputScale scale{origin_, fluid_.units().dx(), pressureUnit_};
    const ibm::MarkerRecord rec = ibm::markerRecord(immersed_->markers(), p, scale);
    SurfaceLoads s;
    s.markerPoints = rec.points;
    for (const auto& f : rec.fields) s.markerFields.push_back({f.name, f.components, f.data});
    for (const auto& f : ibm::elementFields(immersed_->markers(), p, int(structureCase_.model->mesh().triangles.size() + structureCase_.model->mesh().quads.size()), scale))
      s.elementFields.push_back({f.name, f.components, f.data});
    for (int a = 0; a < 3; ++a) s.pressureForce[a] = fluid_.units().forceToSI(p.force[a]);
    return s;
  }

  CoupledTimings timings() const override {
    CoupledTimings t;
    t.fluid = immersed_->lbmSeconds();
    t.immersedBoundary = immersed_->ibmSeconds();
    t.snapshot = immersed_->snapshotSeconds();
    if (loop_) {
      t.structure = loop_->structureSeconds();
      t.coupling = loop_->couplingSeconds();
    }
    return t;
  }

  void save(io::CheckpointWriter& out) const override {
    fluid_.save(out);
    const std::vector<double> clock{time(), double(windows()), double(totalIterations())};
    out.replicated<double>("coupling/clock", std::span<const double>(clock));
    out.replicated<double>("coupling/load", {load_.data(), std::size_t(load_.size())});
    if (!solver_) return;
    const membrane::State& s = solver_->state();
    out.replicated<double>("membrane/d", {s.d.data(), std::size_t(s.d.size())});
    out.replicated<double>("membrane/v", {s.v.data(), std::size_t(s.v.size())});
    out.replicated<double>("membrane/a", {s.a.data(), std::size_t(s.a.size())});
    out.replicated<double>("membrane/force", {s.force.data(), std::size_t(s.force.size())});
    // Tagged with the relaxation's name so a restart with another one is refused.
    std::vector<double> h = accelerator_->history();
    h.insert(h.begin(), double(relaxationTag(accelerator_->name())));
    out.replicated<double>("coupling/accelerator", std::span<const double>(h));
  }

  void load(const io::CheckpointReader& in) override {
    fluid_.load(in);
    const auto clock = in.replicated<double>("coupling/clock");
    load_ = toVector(in.replicated<double>("coupling/load"));
    if (load_.size() != reference_.size())
      throw io::InputError("the checkpoint holds a membrane of " + std::to_string(load_.size() / 3) +
                           " nodes, the case's mesh " + std::to_string(reference_.size() / 3));
    if (loop_) {
      membrane::State s;
      s.time = clock.at(0);
      s.d = toVector(in.replicated<double>("membrane/d"));
      s.v = toVector(in.replicated<double>("membrane/v"));
      s.a = toVector(in.replicated<double>("membrane/a"));
      s.force = toVector(in.replicated<double>("membrane/force"));
      solver_->restore(s);
      const auto h = in.replicated<double>("coupling/accelerator");
      const int tag = relaxationTag(accelerator_->name());
      if (h.empty() || int(h[0]) != tag)
        throw io::InputError("the checkpoint was written with another coupling relaxation than the case's '" +
                             accelerator_->name() + "': restart with the relaxation it was run with");
      try {
        accelerator_->restoreHistory(std::span<const double>(h).subspan(1));
      } catch (const std::invalid_argument& e) {
        throw io::InputError(std::string("the checkpoint's coupling history does not fit the case: ") + e.what());
      }
      loop_->resume(clock.at(0), int(std::lround(clock.at(1))), long(std::lround(clock.at(2))));
    } else {
      time_ = clock.at(0);
      windows_ = int(std::lround(clock.at(1)));
      total_ = long(std::lround(clock.at(2)));
      displacement_ = prescribedDisplacement(*ibCase_.motion, referenceSurface_, time_);
    }
  }

 private:
  // rho_f L / (rho_s h): L the membrane's largest extent, rho_s h the mass
  // per area of its (first) membrane section, for the added-mass message.
  double massRatio(double rhoFluid) const {
    const membrane::Model& model = *structureCase_.model;
    if (model.membraneSections().empty()) return 0;
    Eigen::Vector3d lo = model.reference()[0], hi = lo;
    for (const auto& x : model.reference()) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    const auto& s = model.membraneSections()[0];
    const double areal = s.thickness * s.density;
    return areal > 0 ? rhoFluid * (hi - lo).maxCoeff() / areal : 0;
  }

  // Every marker inside the domain box (non-periodic axes) and in a block
  // that holds fluid, named in SI.
  void checkInDomain(const io::Config& root, const lbm::FluidCase& fc) const {
    const ibm::Markers& m = immersed_->markers();
    const double dx = fluid_.units().dx();
    for (int i = 0; i < m.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        if (fc.faces[2 * a].type == lbm::FaceType::Periodic) continue;
        const double x = fc.min[a] + dx * m.position[i][a];
        if (x < fc.min[a] || x > fc.max[a])
          root.section("membrane")
              .fail("mesh", "a marker of element " + std::to_string(m.element[i]) + " lies at " + "xyz"[a] + " = " +
                                io::formatReal(x) + " m, outside the fluid domain (" + "xyz"[a] + " from " +
                                io::formatReal(fc.min[a]) + " to " + io::formatReal(fc.max[a]) +
                                " m): move the membrane or enlarge the domain");
      }
    try {
      ibm::checkMarkersInDomain(fluid_.domain(), m);  // blocks without fluid (inside obstacles)
    } catch (const io::InputError&) {
      root.section("membrane").fail("mesh", "part of the membrane lies inside an obstacle (in a block without fluid): "
                                            "move the membrane or the obstacle");
    }
  }

  static int relaxationTag(const std::string& name) {
    return name == "constant" ? 1 : name == "aitken" ? 2 : name == "iqn-ils" ? 3 : 0;
  }

  Eigen::VectorXd lastLoad() const { return structureSide_ ? structureSide_->lastLoad() : load_; }

  membrane::MembraneCase structureCase_;
  ibm::ImmersedBoundaryCase ibCase_;
  lbm::CaseFluid<L, Real> fluid_;
  std::optional<ImmersedFluid<L, Real>> immersed_;
  std::optional<ibm::PressureProbe<L, Real>> probe_;
  std::optional<membrane::GeneralizedAlpha> solver_;
  std::optional<MembraneStructure> structureSide_;
  std::unique_ptr<Accelerator> accelerator_;
  std::optional<CoupledLoop> loop_;
  CouplingParams params_;
  AcceleratorParams relaxationParams_;
  std::string relaxation_;
  int steps_ = 1;
  std::array<double, 3> origin_{0, 0, 0};
  double pressureUnit_ = 1;
  Eigen::VectorXd reference_, load_, displacement_, velocity_;
  ibm::Surface referenceSurface_;
  // One-way runs keep their own clock.
  double time_ = 0;
  int windows_ = 0;
  long total_ = 0;
};

template <class L>
std::unique_ptr<CoupledSimulation> make(const io::Config& root, lbm::FluidCase fc, membrane::MembraneCase mc,
                                        ibm::ImmersedBoundaryCase ic, MPI_Comm comm) {
  if (fc.precision == "float")
    return std::make_unique<CaseCoupling<L, float>>(root, std::move(fc), std::move(mc), std::move(ic), comm);
  return std::make_unique<CaseCoupling<L, double>>(root, std::move(fc), std::move(mc), std::move(ic), comm);
}

}  // namespace

std::unique_ptr<CoupledSimulation> makeCoupledSimulation(const io::Config& root, MPI_Comm comm) {
  if (!root.has("membrane"))
    root.section("immersed_boundary").fail("needs a `membrane` section: its mesh is the immersed surface");
  lbm::FluidCase fc = lbm::readFluidCase(root);
  // Without an explicit fluid.dt, the step from fluid.mach is shortened so
  // that a coupling window holds a whole number of steps.
  if (!fc.unitsInput.dt && root.has("coupling")) {
    const double window = root.section("coupling").real("window");
    const double dt = fc.units().dt();
    fc.unitsInput.dt = window / std::ceil(window / dt * (1 - 1e-12));
  }
  membrane::MembraneCase mc = membrane::readMembraneCase(root, comm);
  ibm::ImmersedBoundaryCase ic = ibm::readImmersedBoundaryCase(root);
  if (fc.lattice == "D3Q27") return make<lbm::D3Q27>(root, std::move(fc), std::move(mc), std::move(ic), comm);
  return make<lbm::D3Q19>(root, std::move(fc), std::move(mc), std::move(ic), comm);
}

}  // namespace velarium::coupling
