#pragma once
#include <CLI/CLI.hpp>

namespace velarium::app {
// Registers `velarium bench` and returns a flag telling whether it was chosen.
void addBenchCommand(CLI::App& cli, int& exitCode);
}
