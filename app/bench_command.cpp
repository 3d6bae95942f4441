#include "app/bench_command.hpp"

#include "lbm/benchmark/lattice_benchmark.hpp"
#include "lbm/benchmark/wind_tunnel_benchmark.hpp"

#include <mpi.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace velarium::app {

namespace {
struct BenchArgs {
  lbm::BenchmarkOptions o;
  std::string collision = "trt";
  bool les = false;
  bool json = false;
  bool windTunnel = false;
  std::vector<std::string> without;
};
}  // namespace

void addBenchCommand(CLI::App& cli, int& exitCode) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = cli.add_subcommand("bench", "Measure the fluid kernel against the memory-bandwidth bound");
  cmd->add_option("--lattice", args->o.lattice, "velocity set")->check(CLI::IsMember({"D3Q19", "D3Q27"}))->capture_default_str();
  cmd->add_option("--precision", args->o.precision, "real type")->check(CLI::IsMember({"double", "float"}))->capture_default_str();
  cmd->add_option("--collision", args->collision, "collision model")->check(CLI::IsMember({"bgk", "trt", "regularized", "recursive_regularized"}))->capture_default_str();
  cmd->add_flag("--les", args->les, "Smagorinsky eddy viscosity");
  cmd->add_flag("--forced", args->o.forced,
                "a uniform body force on every cell: the forced (Guo) kernel, its bound counting the force reads");
  cmd->add_option("--cells", args->o.cells, "edge of the periodic box in cells")->check(CLI::Range(8, 1024))->capture_default_str();
  cmd->add_option("--block", args->o.blockSize, "block edge in cells")->check(CLI::Range(4, 512))->capture_default_str();
  cmd->add_option("--steps", args->o.steps, "time steps in all (0: batches of about 0.25 s)")->capture_default_str();
  cmd->add_option("--rounds", args->o.rounds,
                  "rounds of a kernel batch then bandwidth sweeps; each keeps its best round")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_flag("--json", args->json, "one JSON object on one line");
  cmd->add_flag("--wind-tunnel", args->windTunnel,
                "cost of inlet, outlet, sponge, slip sides and obstacles relative to the bulk kernel (same run)");
  cmd->add_option("--without", args->without,
                  "with --wind-tunnel: parts left out, to see what each costs (compare the overheads of two runs)")
      ->check(CLI::IsMember({"obstacles", "sponge", "inlet_layer", "turbulence", "profile", "outlet", "inlet"}))
      ->delimiter(',');
  cmd->callback([args, &exitCode] {
    auto& o = args->o;
    o.collision.model = args->collision == "bgk" ? lbm::CollisionModel::BGK
                        : args->collision == "trt" ? lbm::CollisionModel::TRT
                                                   : lbm::CollisionModel::Regularized;
    o.collision.recursive = args->collision == "recursive_regularized";
    o.collision.les = args->les;
    o.collision.tau = 0.6;
    if (args->windTunnel && o.forced) throw CLI::ValidationError("--forced", "not with --wind-tunnel");
    if (args->windTunnel) {
      lbm::WindTunnelBenchmarkOptions w;
      w.lattice = o.lattice;
      w.precision = o.precision;
      w.collision = o.collision;
      w.cells = o.cells;
      w.blockSize = o.blockSize;
      w.steps = o.steps;
      w.without = args->without;
      const auto t = lbm::runWindTunnelBenchmark(w, MPI_COMM_WORLD);
      int r0 = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &r0);
      if (r0 == 0)
        std::printf(
            "{\"overhead\": %.4f, \"overhead_quartiles\": [%.4f, %.4f, %.4f], \"bulk_placement\": %.4f, "
            "\"bulk_ns_per_cell\": %.3f, "
            "\"tunnel_ns_per_cell\": %.3f, \"step_share\": %.4f, \"obstacle_share\": %.4f, \"layer_share\": %.4f, "
            "\"cells\": %ld, \"tunnel_cells\": %ld, \"obstacle_links\": %ld, \"sponge_cells\": %ld, \"steps\": %ld, "
            "\"lattice\": \"%s\", \"precision\": \"%s\", \"block\": %d}\n",
            t.overhead, t.groupOverhead[0], t.groupOverhead[1], t.groupOverhead[2], t.bulkPlacement,
            1e9 * t.bulkSecondsPerCell,
            1e9 * t.tunnelSecondsPerCell, t.stepShare, t.obstacleShare, t.layerShare, t.cells, t.tunnelCells, t.links,
            t.spongeCells, t.steps, o.lattice.c_str(), o.precision.c_str(), o.blockSize);
      exitCode = 0;
      return;
    }
    if (!args->without.empty()) throw CLI::ValidationError("--without", "only with --wind-tunnel");
    const auto r = lbm::runLatticeBenchmark(o, MPI_COMM_WORLD);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0) return;
    if (args->json) {
      std::printf(
          "{\"mlups\": %.2f, \"bound_mlups\": %.2f, \"fraction\": %.3f, \"bandwidth_gbs\": %.2f, "
          "\"stream_copy_gbs\": %.2f, \"stream_triad_gbs\": %.2f, \"lattice\": \"%s\", \"precision\": \"%s\", "
          "\"collision\": \"%s\", \"les\": %s, \"forced\": %s, \"cells\": %ld, \"threads\": %d, \"ranks\": %d}\n",
          r.mlups, r.boundMlups, r.fraction, r.bandwidthGBs, r.streamCopyGBs, r.streamTriadGBs, o.lattice.c_str(),
          o.precision.c_str(), args->collision.c_str(), args->les ? "true" : "false", o.forced ? "true" : "false", r.cells, r.threads, r.ranks);
    } else {
      std::printf("%s %s %s%s%s, %ld cells, %d rank(s) x %d thread(s), %ld steps\n", o.lattice.c_str(),
                  o.precision.c_str(), args->collision.c_str(), args->les ? "+les" : "", o.forced ? ", forced" : "", r.cells, r.ranks, r.threads,
                  r.steps);
      std::printf("  kernel        %8.1f MLUPS\n", r.mlups);
      std::printf("  bound         %8.1f MLUPS  (in-place %d-array sweep: %.1f GB/s)\n", r.boundMlups,
                  o.lattice == "D3Q27" ? 27 : 19, r.bandwidthGBs);
      std::printf("  fraction      %8.3f\n", r.fraction);
      std::printf("  STREAM copy   %8.1f GB/s, triad %.1f GB/s (for reference)\n", r.streamCopyGBs, r.streamTriadGBs);
    }
    exitCode = 0;
  });
}

}  // namespace velarium::app
