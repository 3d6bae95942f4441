#include "app/fluid_run.hpp"

#include "app/fluid_fields.hpp"
#include "app/monitors.hpp"
#include "app/run_error.hpp"
#include "io/hdf5/block_field_writer.hpp"
#include "io/hdf5/checkpoint_reader.hpp"
#include "io/hdf5/checkpoint_writer.hpp"
#include "io/output/output_directory.hpp"
#include "io/output/progress.hpp"
#include "io/output/summary_json.hpp"
#include "io/output/time_series_writer.hpp"
#include "lbm/options/fluid_schema.hpp"
#include "lbm/solver/fluid_solver.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace velarium::app {

namespace {

// Output times fall on even lattice steps, where the AA populations sit in
// their natural slots and checkpoints are cheapest to reason about.
long evenSteps(double seconds, double dt) {
  long s = long(std::llround(seconds / dt));
  return std::max(2L, s + (s % 2));
}

void writeCheckpoint(const io::OutputDirectory& dir, const lbm::FluidSolver& fluid, const io::Config& config,
                     MPI_Comm comm) {
  io::CheckpointWriter cp(dir.file("checkpoint.h5"), comm, fluid.steps(), fluid.time(), config.toYaml());
  fluid.save(cp);
  cp.close();
}

}  // namespace

int runFluidCase(const io::Config& config, const RunOptions& options, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const lbm::FluidCase fc = lbm::readFluidCase(config);
  const Monitors monitors(config, fc);
  const io::Config time = config.section("time");
  const lbm::Units units = fc.units();
  const double dt = units.dt();
  const long endStep = evenSteps(time.real("end"), dt);
  const long monitorEvery = evenSteps(time.has("monitor_interval") ? time.real("monitor_interval") : time.real("end") / 100, dt);
  const long fieldEvery = time.has("field_interval") ? evenSteps(time.real("field_interval"), dt) : endStep;
  const long checkpointEvery = time.has("checkpoint_interval") ? evenSteps(time.real("checkpoint_interval"), dt) : endStep;

  const io::OutputDirectory dir(options.out);
  auto fluid = lbm::makeFluidSolver(fc, comm);
  std::unique_ptr<io::TimeSeriesWriter> series;
  io::BlockFieldWriter fields(dir.folder("fields"), "fluid", comm);
  if (options.restart) {
    io::CheckpointReader cp(*options.restart, comm);
    fluid->load(cp);
    fields.resume(fluid->time());
    if (rank == 0) {
      std::vector<std::string> cols = monitors.names();
      series = std::make_unique<io::TimeSeriesWriter>(
          io::TimeSeriesWriter::resume(dir.file("timeseries.csv"), cols, fluid->time()));
    }
  } else if (rank == 0) {
    series = std::make_unique<io::TimeSeriesWriter>(dir.file("timeseries.csv"), monitors.names());
  }

  const double cells = double(fluid->domain().allocatedCells());
  io::ProgressOptions po;
  po.totalSteps = endStep;
  po.cellsPerStep = cells;
  po.comm = comm;
  io::Progress progress(po);
  if (rank == 0) {
    std::printf("velarium: %s, %ld cells (%d x %d x %d), %s %s %s%s, tau %.4f, Mach %.3f, dt %.4g s, %ld steps, %d rank(s) x %d thread(s)\n",
                options.caseLabel.c_str(), long(cells), fc.cells[0], fc.cells[1], fc.cells[2], fc.lattice.c_str(),
                fc.precision.c_str(), lbm::toString(fc.collision.effectiveModel()), fc.collision.les ? "+les" : "",
                units.tau(), units.mach(), dt, endStep, ranks, omp_get_max_threads());
    std::fflush(stdout);
  }

  const long firstStep = fluid->steps();
  std::vector<double> last = monitors.sample(*fluid);
  if (!options.restart && series) series->row(fluid->time(), last);
  const auto wall0 = std::chrono::steady_clock::now();
  double fluidSeconds = 0;
  while (fluid->steps() < endStep) {
    const auto t0 = std::chrono::steady_clock::now();
    fluid->step();
    fluid->step();
    fluidSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long s = fluid->steps();
    progress.update(s, fluid->time());
    if (s % monitorEvery == 0 || s == endStep) {
      const double speed = fluid->maxLatticeSpeed();
      if (!(speed < 0.4)) {
        std::ostringstream msg;
        msg << "the fluid diverged at step " << s << " (t = " << fluid->time() << " s): "
            << (std::isnan(speed) ? "non-finite values" : "lattice speed " + std::to_string(speed) + " > 0.4")
            << "; likely cause: too coarse a grid for the Reynolds number or too large a time step. Refine fluid.dx, "
               "lower fluid.mach, or use fluid.collision: recursive_regularized with fluid.les: true. The last good checkpoint "
               "(if any) is kept in "
            << dir.file("checkpoint.h5").string();
        throw RunError(msg.str());
      }
      last = monitors.sample(*fluid);
      if (series) series->row(fluid->time(), last);
    }
    if (s % fieldEvery == 0 || s == endStep) writeFluidFields(fields, *fluid);
    if (s % checkpointEvery == 0 || s == endStep) writeCheckpoint(dir, *fluid, config, comm);
  }
  progress.finish(fluid->steps(), fluid->time());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const long stepsRun = fluid->steps() - firstStep;

  if (rank == 0) {
    io::SummaryJson summary;
    summary.set("case", config.section("case").string("name"));
    summary.set("description", config.section("case").string("description"));
    summary.set("cells", std::int64_t(cells));
    summary.set("steps", std::int64_t(fluid->steps()));
    summary.set("steps_this_run", std::int64_t(stepsRun));
    summary.set("time_s", fluid->time());
    summary.set("dt_s", dt);
    summary.set("wall_time_s", wall);
    summary.set("mlups", wall > 0 ? cells * double(stepsRun) / wall / 1e6 : 0.0);
    summary.set("ranks", ranks);
    summary.set("threads", omp_get_max_threads());
    summary.set("lattice", fc.lattice);
    summary.set("precision", fc.precision);
    summary.set("collision", lbm::toString(fc.collision.effectiveModel()));
    summary.set("tau", units.tau());
    summary.set("mach", units.mach());
    summary.set("share.fluid", wall > 0 ? fluidSeconds / wall : 0.0);
    for (std::size_t i = 0; i < last.size(); ++i) summary.set("monitors." + monitors.names()[i], last[i]);
    summary.write(dir.file("summary.json"));
    std::printf("velarium: wrote %s\n", dir.path().string().c_str());
  }
  return 0;
}

}  // namespace velarium::app
