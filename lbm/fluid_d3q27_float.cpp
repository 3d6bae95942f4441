// One lattice/precision pair per translation unit: the kernels are large
// templates, and separate units compile in parallel.
#include "lbm/fluid.cpp.inc"

namespace velarium::lbm {
template class Fluid<D3Q27, float>;
}
