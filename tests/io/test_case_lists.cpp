// Lists of sections, with and without a `type` that picks the item's keys.
#include "case_fixture.hpp"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace velarium::io::test {

namespace {
const char* kMonitors =
    "fluid:\n"
    "  dx: 1\n"
    "monitors:\n"
    "  - name: tip\n"
    "    type: probe\n"
    "    at: [1, 2, 3]\n"
    "  - type: force\n"
    "    name: lift\n";
}  // namespace

TEST(CaseLists, ItemsAreCheckedAgainstTheirVariant) {
  const auto file = writeCase(kMonitors);
  const auto monitors = loadCase(file, makeSchema()).list("monitors");
  ASSERT_EQ(monitors.size(), 2u);
  EXPECT_EQ(monitors[0].string("type"), "probe");
  EXPECT_EQ(monitors[0].vector3("at"), (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(monitors[1].string("component"), "z");  // variant default
  EXPECT_FALSE(monitors[1].has("at"));
  EXPECT_EQ(monitors[1].name(), "monitors[1]");
  EXPECT_EQ(monitors[1].where(), file.string() + ":7");
}

TEST(CaseLists, KeyOfAnotherVariantIsUnknown) {
  const auto file = writeCase(std::string(kMonitors) + "    at: [0, 0, 0]\n");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }),
              StartsWith(file.string() + ":9: unknown key 'monitors[1].at'"));
}

TEST(CaseLists, ErrorsInsideAnItemNameTheItem) {
  const auto file = writeCase("fluid:\n  dx: 1\nmonitors:\n  - name: tip\n    type: probe\n    at: [1, 2]\n");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }),
              StartsWith(file.string() + ":6: monitors[0].at = [1, 2]: expected a list of 3 real numbers"));
}

TEST(CaseLists, MissingOrUnknownType) {
  const auto file = writeCase("fluid:\n  dx: 1\nmonitors:\n  - name: tip\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":4: monitors[0] has no 'type': say which kind of item it is, one of probe, force");
  const auto file2 = writeCase("fluid:\n  dx: 1\nmonitors:\n  - name: tip\n    type: prob\n");
  EXPECT_EQ(inputError([&] { loadCase(file2, makeSchema()); }),
            file2.string() + ":5: monitors[0].type = prob: unknown choice; valid: probe, force (did you mean probe?)");
}

TEST(CaseLists, MissingRequiredKeyInAnItem) {
  const auto file = writeCase("fluid:\n  dx: 1\nmonitors:\n  - type: force\n");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }),
              StartsWith(file.string() + ":4: missing required key 'monitors[0].name'"));
}

TEST(CaseLists, ListMustHoldMaps) {
  const auto file = writeCase("fluid:\n  dx: 1\nmonitors:\n  - tip\n");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }),
              StartsWith(file.string() + ":4: monitors[0] = tip: expected a map"));
  const auto file2 = writeCase("fluid:\n  dx: 1\nmonitors: tip\n");
  EXPECT_THAT(inputError([&] { loadCase(file2, makeSchema()); }),
              StartsWith(file2.string() + ":3: monitors = tip: expected a list of sections"));
}

TEST(CaseLists, OverrideAddressesItemsByIndex) {
  const auto file = writeCase(kMonitors);
  const auto monitors = loadCase(file, makeSchema(), {"monitors.1.component=x"}).list("monitors");
  EXPECT_EQ(monitors[1].string("component"), "x");
  EXPECT_EQ(monitors[1].where("component"), "--set monitors.1.component=x");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema(), {"monitors.5.name=a"}); }),
              StartsWith("--set monitors.5.name=a: 'monitors' is a list of 2 items"));
}

}  // namespace velarium::io::test
