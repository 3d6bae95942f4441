// Case loading: defaults, overrides, and one test per kind of input error,
// each asserting the message names the file, the line and the key.
#include "case_fixture.hpp"

#include <gmock/gmock.h>

using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace velarium::io::test {

namespace {

const char* kGood =
    "fluid:\n"
    "  dx: 0.01\n"
    "  les: yes\n"
    "coupling:\n"
    "  relaxation: 0.3\n";

}  // namespace

TEST(CaseSchema, FillsDefaultsAndGivesTypedValues) {
  const auto file = writeCase(kGood);
  const Config cfg = loadCase(file, makeSchema());
  const Config fluid = cfg.section("fluid");
  EXPECT_DOUBLE_EQ(fluid.real("dx"), 0.01);
  EXPECT_DOUBLE_EQ(fluid.real("viscosity"), 1.5e-5);
  EXPECT_EQ(fluid.string("lattice"), "D3Q19");
  EXPECT_EQ(fluid.integer("block"), 16);
  EXPECT_TRUE(fluid.boolean("les"));
  EXPECT_EQ(fluid.vector3("gravity"), (std::array<double, 3>{0, 0, -9.81}));
  EXPECT_FALSE(fluid.has("mach"));  // optional without default
  EXPECT_TRUE(fluid.has("viscosity"));
  EXPECT_DOUBLE_EQ(cfg.section("coupling").real("relaxation"), 0.3);
  EXPECT_EQ(cfg.section("output").string("name"), "run");  // absent section filled with defaults
  EXPECT_FALSE(cfg.has("geometry"));                        // optional section left out
  EXPECT_TRUE(cfg.list("monitors").empty());
  EXPECT_EQ(fluid.where("dx"), file.string() + ":2");
  EXPECT_EQ(fluid.name(), "fluid");
}

TEST(CaseSchema, ProgramBugsAreLogicErrors) {
  const Config fluid = loadCase(writeCase(kGood), makeSchema()).section("fluid");
  EXPECT_THROW(fluid.integer("dx"), std::logic_error);
  EXPECT_THROW(fluid.real("nonsense"), std::logic_error);
  EXPECT_THROW(fluid.real("mach"), std::logic_error);
}

TEST(CaseSchema, OutOfRangeNamesFileLineKeyValueAndBound) {
  const auto file = writeCase("fluid:\n  viscosity: 1e-6\n  dx: -0.5\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":3: fluid.dx = -0.5: must be > 0 m");
  const auto file2 = writeCase("fluid:\n  dx: 1\n  block: 200\n");
  EXPECT_EQ(inputError([&] { loadCase(file2, makeSchema()); }),
            file2.string() + ":3: fluid.block = 200: must be in [4, 128] cells");
}

TEST(CaseSchema, UnknownKeySuggestsTheNearest) {
  const auto file = writeCase("fluid:\n  dx: 1\ncoupling:\n  relaxtion: 0.5\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":4: unknown key 'coupling.relaxtion' \u2014 did you mean 'coupling.relaxation'?");
}

TEST(CaseSchema, UnknownKeyFarFromAnyListsTheValidOnes) {
  const auto file = writeCase("fluid:\n  dx: 1\n  colour: red\n");
  const std::string message = inputError([&] { loadCase(file, makeSchema()); });
  EXPECT_THAT(message, StartsWith(file.string() + ":3: unknown key 'fluid.colour'"));
  EXPECT_THAT(message, HasSubstr("valid keys in 'fluid': dx, viscosity, lattice"));
}

TEST(CaseSchema, KeyInTheWrongSectionNamesTheRightOne) {
  const auto file = writeCase("fluid:\n  dx: 1\ncoupling:\n  interval: 0.5\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":4: unknown key 'coupling.interval' \u2014 did you mean 'output.interval' (another section)?");
}

TEST(CaseSchema, ListElementOutOfRange) {
  const auto file = writeCase("fluid:\n  dx: 1\ngeometry:\n  mesh: case.yaml\n  thickness: [0.001, -1]\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":5: geometry.thickness[1] = -1: must be > 0 m");
}

TEST(CaseSchema, UnknownSection) {
  const auto file = writeCase("fluid:\n  dx: 1\nfluidd:\n  dx: 2\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":3: unknown key 'fluidd' \u2014 did you mean 'fluid'?");
}

TEST(CaseSchema, WrongType) {
  const auto file = writeCase("fluid:\n  dx: fine\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":2: fluid.dx = fine: expected a real number in m");
  const auto file2 = writeCase("fluid:\n  dx: 1\n  block: 16.5\n");
  EXPECT_THAT(inputError([&] { loadCase(file2, makeSchema()); }),
              StartsWith(file2.string() + ":3: fluid.block = 16.5: expected an integer"));
  const auto file3 = writeCase("fluid:\n  dx: 1\n  les: maybe\n");
  EXPECT_EQ(inputError([&] { loadCase(file3, makeSchema()); }),
            file3.string() + ":3: fluid.les = maybe: expected true or false");
  const auto file4 = writeCase("fluid:\n  dx: [1, 2]\n");
  EXPECT_EQ(inputError([&] { loadCase(file4, makeSchema()); }),
            file4.string() + ":2: fluid.dx = [1, 2]: expected a real number in m, got a list");
  const auto file5 = writeCase("fluid: 3\n");
  EXPECT_THAT(inputError([&] { loadCase(file5, makeSchema()); }),
              StartsWith(file5.string() + ":1: fluid = 3: expected a section"));
}

TEST(CaseSchema, LongOrMultiLineValuesKeepTheMessageOnOneLine) {
  const auto file = writeCase("fluid:\n  dx: |\n    first line\n    second line\n");
  const std::string message = inputError([&] { loadCase(file, makeSchema()); });
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_THAT(message, StartsWith(file.string() + ":2: fluid.dx = first line second line: expected"));
}

TEST(CaseSchema, IntegerAcceptsWholeRealNotation) {
  const Config cfg = loadCase(writeCase("fluid:\n  dx: 1\n  block: 3.2e1\n"), makeSchema());
  EXPECT_EQ(cfg.section("fluid").integer("block"), 32);
}

TEST(CaseSchema, EmptyValue) {
  const auto file = writeCase("fluid:\n  dx:\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":2: fluid.dx has no value: expected a real number in m");
}

TEST(CaseSchema, MissingRequiredKey) {
  const auto file = writeCase("fluid:\n  viscosity: 1e-6\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":1: missing required key 'fluid.dx' (cell edge length; a real number in m)");
  // A whole section missing: blamed on the file.
  const auto file2 = writeCase("coupling:\n  relaxation: 0.5\n");
  EXPECT_THAT(inputError([&] { loadCase(file2, makeSchema()); }),
              StartsWith(file2.string() + ": missing required key 'fluid.dx'"));
}

TEST(CaseSchema, UnknownChoiceListsTheValidOnes) {
  const auto file = writeCase("fluid:\n  dx: 1\n  lattice: d3q19\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":3: fluid.lattice = d3q19: unknown choice; valid: D3Q19, D3Q27 (did you mean D3Q19?)");
}

TEST(CaseSchema, Vector3NeedsThreeNumbers) {
  const auto file = writeCase("fluid:\n  dx: 1\n  gravity: [0, -9.81]\n");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }),
              StartsWith(file.string() + ":3: fluid.gravity = [0, -9.81]: expected a list of 3 real numbers"));
  const auto file2 = writeCase("fluid:\n  dx: 1\n  gravity: [0, up, 1]\n");
  EXPECT_EQ(inputError([&] { loadCase(file2, makeSchema()); }),
            file2.string() + ":3: fluid.gravity[1] = up: expected a real number in m/s^2");
}

TEST(CaseSchema, FilesAreFoundBesideTheCase) {
  const auto file = writeCase("fluid:\n  dx: 1\ngeometry:\n  mesh: roof.stl\n  thickness: [0.001, 0.002]\n");
  std::ofstream(file.parent_path() / "roof.stl") << "solid\n";
  const Config cfg = loadCase(file, makeSchema());
  ASSERT_TRUE(cfg.has("geometry"));
  EXPECT_EQ(cfg.section("geometry").path("mesh"), file.parent_path() / "roof.stl");
  EXPECT_EQ(cfg.section("geometry").realList("thickness"), (std::vector<double>{0.001, 0.002}));
}

TEST(CaseSchema, MissingFile) {
  const auto file = writeCase("fluid:\n  dx: 1\ngeometry:\n  mesh: nowhere.stl\n");
  const std::string message = inputError([&] { loadCase(file, makeSchema()); });
  EXPECT_THAT(message, StartsWith(file.string() + ":4: geometry.mesh = nowhere.stl: file not found"));
  EXPECT_THAT(message, HasSubstr((file.parent_path() / "nowhere.stl").string()));
}

TEST(CaseSchema, MalformedYamlGivesTheParserLine) {
  const auto file = writeCase("fluid:\n  dx: 1\n  lattice: [D3Q19\n");
  const std::string message = inputError([&] { loadCase(file, makeSchema()); });
  EXPECT_THAT(message, StartsWith(file.string() + ":"));
  EXPECT_THAT(message, HasSubstr("malformed YAML"));
  const auto file2 = writeCase("fluid:\n  dx: 1\n   viscosity: 2\n");
  EXPECT_THAT(inputError([&] { loadCase(file2, makeSchema()); }),
              StartsWith(file2.string() + ":3: malformed YAML"));
}

TEST(CaseSchema, UnreadableFile) {
  const auto file = freshFolder() / "absent.yaml";
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }),
              StartsWith(file.string() + ": cannot read the case file"));
}

TEST(CaseSchema, DuplicateKey) {
  const auto file = writeCase("fluid:\n  dx: 1\n  dx: 2\n");
  EXPECT_EQ(inputError([&] { loadCase(file, makeSchema()); }),
            file.string() + ":3: duplicate key 'fluid.dx' (first given at line 2)");
}

TEST(CaseSchema, NotAMap) {
  const auto file = writeCase("- fluid\n- coupling\n");
  EXPECT_THAT(inputError([&] { loadCase(file, makeSchema()); }), StartsWith(file.string() + ":1: "));
}

TEST(CaseSchema, OverridesReplaceAndAdd) {
  const auto file = writeCase(kGood);
  const Config cfg = loadCase(file, makeSchema(),
                              {"fluid.dx=0.02", "fluid.lattice=D3Q27", "output.name=roof",
                               "fluid.gravity=[1, 2, 3]", "fluid.gravity.2=5", "fluid.mach=0.1"});
  EXPECT_DOUBLE_EQ(cfg.section("fluid").real("dx"), 0.02);
  EXPECT_EQ(cfg.section("fluid").string("lattice"), "D3Q27");
  EXPECT_EQ(cfg.section("output").string("name"), "roof");
  EXPECT_EQ(cfg.section("fluid").vector3("gravity"), (std::array<double, 3>{1, 2, 5}));
  EXPECT_DOUBLE_EQ(cfg.section("fluid").real("mach"), 0.1);
  EXPECT_EQ(cfg.section("fluid").where("dx"), "--set fluid.dx=0.02");
}

TEST(CaseSchema, BadOverridesAreBlamedOnTheOption) {
  const auto file = writeCase(kGood);
  const Schema schema = makeSchema();
  EXPECT_EQ(inputError([&] { loadCase(file, schema, {"coupling.relaxtion=0.5"}); }),
            "--set coupling.relaxtion=0.5: unknown key 'coupling.relaxtion' \u2014 did you mean "
            "'coupling.relaxation'?");
  EXPECT_EQ(inputError([&] { loadCase(file, schema, {"fluid.dx=-1"}); }),
            "--set fluid.dx=-1: fluid.dx = -1: must be > 0 m");
  EXPECT_THAT(inputError([&] { loadCase(file, schema, {"fluid.dx"}); }),
              StartsWith("--set fluid.dx: expected key.path=value"));
  EXPECT_THAT(inputError([&] { loadCase(file, schema, {"fluid.dx.x=1"}); }),
              StartsWith("--set fluid.dx.x=1: 'fluid.dx' is a value, not a section"));
}

TEST(CaseSchema, LoadsFromText) {
  const Config cfg = loadCaseText(kGood, "built-in default case", makeSchema());
  EXPECT_DOUBLE_EQ(cfg.section("fluid").real("dx"), 0.01);
  EXPECT_EQ(cfg.section("fluid").where("dx"), "built-in default case:2");
  EXPECT_EQ(inputError([&] { loadCaseText("fluid:\n  dx: 0\n", "built-in", makeSchema()); }),
            "built-in:2: fluid.dx = 0: must be > 0 m");
}

TEST(CaseSchema, FailGivesTheSameQualityForCrossKeyChecks) {
  const auto file = writeCase(kGood);
  const Config fluid = loadCase(file, makeSchema()).section("fluid");
  EXPECT_EQ(inputError([&] { fluid.fail("dx", "gives lattice Mach 0.31 (> 0.2): reduce dx"); }),
            file.string() + ":2: fluid.dx = 0.01: gives lattice Mach 0.31 (> 0.2): reduce dx");
  // A defaulted key is blamed on its section, and says it was the default.
  EXPECT_EQ(inputError([&] { fluid.fail("viscosity", "too small for this dx"); }),
            file.string() + ":1: fluid.viscosity = 1.5e-05 (default): too small for this dx");
  EXPECT_EQ(inputError([&] { fluid.fail("needs a wall"); }), file.string() + ":1: fluid: needs a wall");
}

TEST(CaseSchema, EffectiveCaseReadsBackTheSame) {
  const Schema schema = makeSchema();
  const Config cfg = loadCase(writeCase(kGood), schema, {"fluid.viscosity=2e-5"});
  const Config again = loadCaseText(cfg.toYaml(), "effective", schema);
  EXPECT_EQ(again.toYaml(), cfg.toYaml());
  EXPECT_DOUBLE_EQ(again.section("fluid").real("viscosity"), 2e-5);
}

TEST(CaseSchema, SchemaBugsAreLogicErrors) {
  Schema schema;
  auto& s = schema.section("a", "a");
  s.real("x", "m", "x");
  EXPECT_THROW(s.real("x", "m", "again"), std::logic_error);
  EXPECT_THROW(s.real("y", "m", "y").required().defaultValue(1.0), std::logic_error);
}

}  // namespace velarium::io::test
