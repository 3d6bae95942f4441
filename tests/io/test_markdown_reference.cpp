// The generated reference page carries every key with type, unit, range,
// default and doc, one table per section.
#include "case_fixture.hpp"
#include "io/case/markdown_reference.hpp"

#include <gmock/gmock.h>

using ::testing::HasSubstr;

namespace velarium::io::test {

TEST(MarkdownReference, OneTablePerSectionWithEveryColumn) {
  const std::string page = markdownReference(makeSchema());
  EXPECT_THAT(page, HasSubstr("# Test reference\n"));
  EXPECT_THAT(page, HasSubstr("## `fluid`\n\nLattice-Boltzmann fluid"));
  EXPECT_THAT(page, HasSubstr("| key | type | unit | range | default | description |"));
  EXPECT_THAT(page, HasSubstr("| `dx` | real | m | > 0 | **required** | cell edge length |"));
  EXPECT_THAT(page, HasSubstr("| `viscosity` | real | m^2/s | > 0 | `1.5e-05` | kinematic viscosity |"));
  EXPECT_THAT(page, HasSubstr("| `lattice` | one of `D3Q19`, `D3Q27` |  |  | `D3Q19` | velocity set |"));
  EXPECT_THAT(page, HasSubstr("| `block` | integer | cells | [4, 128] | `16` | block edge length |"));
  EXPECT_THAT(page, HasSubstr("| `gravity` | vector3 | m/s^2 |  | `[0, 0, -9.81]` |"));
  EXPECT_THAT(page, HasSubstr("| `mach` | real | 1 | (0, 0.2] | optional |"));
  EXPECT_THAT(page, HasSubstr("## `geometry`\n\nMembrane geometry from a file. Optional"));
  EXPECT_THAT(page, HasSubstr("## `monitors[]`"));
  EXPECT_THAT(page, HasSubstr("| `type` | one of `probe`, `force` |"));
  EXPECT_THAT(page, HasSubstr("## `monitors[] with type: probe`"));
  EXPECT_THAT(page, HasSubstr("| `at` | vector3 | m |  | **required** | probe position |"));
}

}  // namespace velarium::io::test
