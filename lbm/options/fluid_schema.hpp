#pragma once
// The `fluid:` and `domain:` sections of a case: declared once here with
// units, ranges and docs (docs/config.md is generated from them), and read
// into a FluidCase with the cross-key checks (Mach, tau, block fit).
#include "io/case/config.hpp"
#include "io/case/schema.hpp"
#include "lbm/options/fluid_case.hpp"

namespace velarium::lbm {

void declareFluidSchema(io::Schema& schema);
FluidCase readFluidCase(const io::Config& root);

}  // namespace velarium::lbm
