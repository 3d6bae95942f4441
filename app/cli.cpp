#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <velarium/version.hpp>

#include <iostream>

namespace velarium::app {

int runCommandLine(int argc, char** argv) {
  CLI::App cli{"velarium: thin membrane structures in wind (lattice-Boltzmann FSI)"};
  cli.set_version_flag("--version", std::string("velarium ") + kVersion);
  cli.require_subcommand(0, 1);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  return 0;
}

}  // namespace velarium::app
