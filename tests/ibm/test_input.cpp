// Bad input is refused with io::InputError (the app maps it to exit code 2).
#include "ibm/checks.hpp"
#include "ibm/pressure.hpp"
#include "ibm/validation/plate.hpp"
#include "io/input_error.hpp"
#include "lbm/lattice.hpp"

#include <gtest/gtest.h>

using namespace velarium;

TEST(Input, MarkersOutsideDomain) {
  lbm::Domain domain({{2, 2, 1}, 8, {false, false, true}}, MPI_COMM_SELF);
  ibm::Markers inside(ibm::plateX(8.3, 1, 15, 0, 8), 1);
  EXPECT_NO_THROW(ibm::checkMarkersInDomain(domain, inside));
  ibm::Markers outside(ibm::plateX(17.5, 1, 15, 0, 8), 1);  // x beyond 16
  EXPECT_THROW(ibm::checkMarkersInDomain(domain, outside), io::InputError);
  ibm::Markers below(ibm::plateX(3, -2, 5, 0, 8), 1);  // y < 0
  EXPECT_THROW(ibm::checkMarkersInDomain(domain, below), io::InputError);
  // z is periodic: any z is inside.
  ibm::Markers wrapped(ibm::plateX(8.3, 1, 15, 6, 11), 1);
  EXPECT_NO_THROW(ibm::checkMarkersInDomain(domain, wrapped));
}

TEST(Input, MarkersInBlockWithoutFluid) {
  lbm::Domain domain({{2, 1, 1}, 8, {false, false, false}}, MPI_COMM_SELF,
                     [](const std::array<int, 3>& b) { return b[0] == 0; });
  ibm::Markers m(ibm::plateX(12, 1, 7, 1, 7), 1);
  EXPECT_THROW(ibm::checkMarkersInDomain(domain, m), io::InputError);
}

TEST(Input, CoarseSpacing) {
  EXPECT_THROW(ibm::Markers(ibm::plateX(8, 0, 8, 0, 8), 2.01), io::InputError);
}

TEST(Input, ProbeOffsetInsideKernel) {
  lbm::Domain domain({{1, 1, 1}, 8, {true, true, true}}, MPI_COMM_SELF);
  using P = ibm::PressureProbe<lbm::D3Q19, double>;
  EXPECT_THROW(P(domain, ibm::KernelType::Peskin4, {1.5, 1, 0}), io::InputError);
  EXPECT_NO_THROW(P(domain, ibm::KernelType::Peskin4, {2, 1, 0}));
  EXPECT_NO_THROW(P(domain, ibm::KernelType::Roma3, {1.5, 1, 0}));
  EXPECT_THROW(P(domain, ibm::KernelType::Peskin4, {3, 0, 0}), io::InputError);
}
