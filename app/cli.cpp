#include "app/cli.hpp"

#include "app/bench_command.hpp"

#include <CLI/CLI.hpp>
#include <mpi.h>
#include <velarium/version.hpp>

#include <iostream>

namespace velarium::app {

int runCommandLine(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int exitCode = 0;
  {
    CLI::App cli{"velarium: thin membrane structures in wind (lattice-Boltzmann FSI)"};
    cli.set_version_flag("--version", std::string("velarium ") + kVersion);
    cli.require_subcommand(1);
    addBenchCommand(cli, exitCode);
    try {
      cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      exitCode = cli.exit(e);
    }
  }
  MPI_Finalize();
  return exitCode;
}

}  // namespace velarium::app
