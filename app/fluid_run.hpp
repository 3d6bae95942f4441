#pragma once
// Runs a fluid case from t = 0 or from a checkpoint to time.end, writing
// DIR/summary.json, DIR/timeseries.csv, DIR/fields/*.h5+.xmf and
// DIR/checkpoint.h5. All files appear atomically under their final names.
#include "io/case/config.hpp"

#include <mpi.h>

#include <filesystem>
#include <optional>
#include <string>

namespace velarium::app {

struct RunOptions {
  std::filesystem::path out = "out";
  std::optional<std::filesystem::path> restart;  // a checkpoint.h5
  std::string caseLabel;                         // file name or "built-in default case"
};

// Returns the process exit code; throws io::InputError for bad input and
// RunError for a diverging run.
int runFluidCase(const io::Config& config, const RunOptions& options, MPI_Comm comm);

}  // namespace velarium::app
