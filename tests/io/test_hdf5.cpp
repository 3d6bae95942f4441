// Parallel HDF5 + XDMF, run on 1 and 2 ranks: every rank writes its own rows,
// everything reads back equal to what was meant, and the .xmf files are
// well-formed and point at datasets that exist with the right shapes.
#include "io/case/text.hpp"
#include "io/hdf5/block_field_writer.hpp"
#include "io/hdf5/h5_file.hpp"
#include "io/hdf5/surface_writer.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace velarium::io::test {

namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}
std::uint64_t exscan(std::uint64_t mine) {
  unsigned long long in = mine, out = 0;
  MPI_Exscan(&in, &out, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return rank() == 0 ? 0 : out;
}

// One folder per test and rank count (the 1- and 2-rank runs may overlap),
// the same on every rank.
std::filesystem::path folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::current_path() / "io_hdf5_tmp" /
             (std::string(info->test_suite_name()) + "." + info->name() + ".np" + std::to_string(size()));
  if (rank() == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every reference in an .xmf names an existing dataset of the file beside it.
void expectReferencesResolve(const std::filesystem::path& xmf, std::size_t expectedReferences) {
  const std::string xml = slurp(xmf);
  EXPECT_EQ(xmlProblem(xml), "") << xmf;
  const auto refs = hdfReferences(xml);
  EXPECT_EQ(refs.size(), expectedReferences);
  for (const auto& ref : refs) {
    const auto h5 = xmf.parent_path() / ref.file;
    ASSERT_TRUE(std::filesystem::exists(h5)) << ref.file;
    H5File file = H5File::open(h5, MPI_COMM_SELF);
    EXPECT_TRUE(file.exists(ref.dataset)) << ref.file << ":/" << ref.dataset;
  }
}

}  // namespace

TEST(H5File, EachRankWritesItsRowsAndReadsThemBack) {
  const auto dir = folder();
  const auto path = dir / "slabs.h5";
  const std::uint64_t rows = 2 + rank(), first = exscan(rows);
  std::vector<std::int64_t> ints;
  std::vector<double> reals;
  std::vector<float> floats;
  std::vector<std::uint8_t> bytes;
  for (std::uint64_t r = first; r < first + rows; ++r) {
    for (int c = 0; c < 3; ++c) {
      ints.push_back(std::int64_t(r) * 10 + c - (std::int64_t{1} << 40));
      reals.push_back(double(r) + c / 3.0);
    }
    floats.push_back(float(r) * 0.5f);
    bytes.push_back(std::uint8_t(r % 256));
  }
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.createGroup("fluid/state");
    file.write<std::int64_t>("fluid/state/ids", ints, {3});
    file.write<double>("reals", reals, {1, 3});
    file.write<float>("floats", floats);
    file.write<std::uint8_t>("flags", bytes);
    file.setAttribute("/", "case", std::string("roof.yaml"));
    file.setAttribute("fluid", "dx", 0.125);
    file.setAttribute("reals", "step", std::int64_t{42});
    EXPECT_FALSE(std::filesystem::exists(path));  // not under its name before close()
    file.close();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  const H5File file = H5File::open(path, MPI_COMM_WORLD);
  std::uint64_t total = 0;
  for (int r = 0; r < size(); ++r) total += 2 + r;
  EXPECT_EQ(file.shape("fluid/state/ids"), (std::vector<std::uint64_t>{total, 3}));
  EXPECT_EQ(file.shape("reals"), (std::vector<std::uint64_t>{total, 1, 3}));
  EXPECT_EQ(file.readMine<std::int64_t>("fluid/state/ids", rows), ints);
  EXPECT_EQ(file.readMine<double>("reals", rows), reals);
  EXPECT_EQ(file.readMine<float>("floats", rows), floats);
  EXPECT_EQ(file.readMine<std::uint8_t>("flags", rows), bytes);
  const auto all = file.readAll<float>("floats");
  ASSERT_EQ(all.size(), total);
  for (std::uint64_t r = 0; r < total; ++r) EXPECT_EQ(all[r], float(r) * 0.5f);
  EXPECT_EQ(file.stringAttribute("/", "case"), "roof.yaml");
  EXPECT_EQ(file.realAttribute("fluid", "dx"), 0.125);
  EXPECT_EQ(file.integerAttribute("reals", "step"), 42);
  EXPECT_TRUE(file.exists("fluid/state/ids"));
  EXPECT_FALSE(file.exists("fluid/nothing/here"));
  EXPECT_THROW(file.read<double>("reals", total, 1), std::runtime_error);
}

TEST(H5File, AbandonedFileLeavesNothing) {
  const auto dir = folder();
  {
    H5File file = H5File::create(dir / "broken.h5", MPI_COMM_WORLD);
    std::vector<double> values(4, 1.0);
    file.write<double>("x", values);
  }  // no close(): as if an exception had unwound
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(BlockFieldWriter, RoundTripAndXdmf) {
  const auto dir = folder();
  const int n = 4;
  const std::uint64_t cells = n * n * n, mine = rank() + 1, first = exscan(mine);
  std::uint64_t blocks = 0;
  for (int r = 0; r < size(); ++r) blocks += r + 1;
  BlockLayout layout{n, 0.25, {}};
  std::vector<double> pressure;
  std::vector<float> velocity;
  std::vector<std::uint8_t> flags;
  for (std::uint64_t b = first; b < first + mine; ++b) {
    layout.origins.push_back({double(b) * n * 0.25, 1.0, -2.0});
    for (std::uint64_t c = 0; c < cells; ++c) {
      pressure.push_back(double(b) * 1000 + double(c));
      for (int k = 0; k < 3; ++k) velocity.push_back(float(b) + float(c) * 0.01f + float(k));
      flags.push_back(std::uint8_t((b + c) % 3));
    }
  }
  BlockFieldWriter writer(dir, "fluid", MPI_COMM_WORLD);
  for (int step : {0, 10}) {
    auto frame = writer.frame(step, step * 0.001, layout);
    frame.scalar<double>("pressure", pressure);
    frame.vector<float>("velocity", velocity);
    frame.scalar<std::uint8_t>("flags", flags);
    frame.close();
  }

  const H5File file = H5File::open(dir / "fluid_00000010.h5", MPI_COMM_WORLD);
  EXPECT_EQ(file.shape("pressure"), (std::vector<std::uint64_t>{blocks, 4, 4, 4}));
  EXPECT_EQ(file.shape("velocity"), (std::vector<std::uint64_t>{blocks, 4, 4, 4, 3}));
  EXPECT_EQ(file.readMine<double>("pressure", mine), pressure);
  EXPECT_EQ(file.readMine<float>("velocity", mine), velocity);
  EXPECT_EQ(file.readMine<std::uint8_t>("flags", mine), flags);
  const auto origins = file.readAll<double>("origins");
  ASSERT_EQ(origins.size(), blocks * 3);
  for (std::uint64_t b = 0; b < blocks; ++b) EXPECT_EQ(origins[3 * b], double(b));  // independent of ranks
  // Global layout independent of the rank count: block b's first value.
  const auto all = file.readAll<double>("pressure");
  for (std::uint64_t b = 0; b < blocks; ++b) EXPECT_EQ(all[b * cells], double(b) * 1000);
  EXPECT_DOUBLE_EQ(file.realAttribute("/", "time"), 0.01);

  if (rank() == 0) {
    const auto xmf = dir / "fluid_00000010.xmf";
    expectReferencesResolve(xmf, blocks * 3);
    const std::string xml = slurp(xmf);
    EXPECT_EQ(countOf(xml, "TopologyType=\"3DCoRectMesh\" Dimensions=\"5 5 5\""), blocks);
    EXPECT_EQ(countOf(xml, "CollectionType=\"Spatial\""), 1u);
    EXPECT_NE(xml.find("<Time Value=\"0.01\"/>"), std::string::npos);
    // Last block: hyperslab row and its origin, z y x.
    const std::string last = std::to_string(blocks - 1);
    EXPECT_NE(xml.find(">" + last + " 0 0 0 1 1 1 1 1 4 4 4</DataItem>"), std::string::npos);
    EXPECT_NE(xml.find(">-2 1 " + formatReal(double(blocks - 1)) + "</DataItem>"), std::string::npos);
    const std::string series = slurp(writer.seriesPath());
    EXPECT_EQ(xmlProblem(series), "");
    EXPECT_EQ(countOf(series, "<xi:include href=\"fluid_000000"), 2u);
    EXPECT_NE(series.find("CollectionType=\"Temporal\""), std::string::npos);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // A restart at t = 0.005 forgets the later frame.
  writer.resume(0.005);
  if (rank() == 0) {
    EXPECT_EQ(countOf(slurp(writer.seriesPath()), "<xi:include"), 1u);
  }
}

TEST(SurfaceWriter, ReplicatedMeshFromRankZero) {
  const auto dir = folder();
  // Two triangles of a unit square, passed on rank 0 only.
  const std::vector<double> points{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::vector<std::int64_t> triangles{0, 1, 2, 0, 2, 3};
  const std::vector<double> displacement{0, 0, 0, 0, 0, 0.1, 0, 0, 0.2, 0, 0, 0.3};
  const std::vector<double> tension{100, 200};
  const bool root = rank() == 0;
  SurfaceMesh mesh;
  if (root) mesh = {points, triangles, 3};
  SurfaceWriter writer(dir, "membrane", MPI_COMM_WORLD);
  auto frame = writer.frame(5, 0.5, mesh);
  frame.pointData<double>("displacement", root ? std::span<const double>(displacement) : std::span<const double>(), 3);
  frame.cellData<double>("tension", root ? std::span<const double>(tension) : std::span<const double>());
  frame.close();

  const H5File file = H5File::open(dir / "membrane_00000005.h5", MPI_COMM_WORLD);
  EXPECT_EQ(file.readAll<double>("points"), points);
  EXPECT_EQ(file.readAll<std::int64_t>("cells"), triangles);
  EXPECT_EQ(file.readAll<double>("displacement"), displacement);
  EXPECT_EQ(file.readAll<double>("tension"), tension);
  if (root) {
    const auto xmf = dir / "membrane_00000005.xmf";
    expectReferencesResolve(xmf, 4);
    const std::string xml = slurp(xmf);
    EXPECT_NE(xml.find("TopologyType=\"Triangle\" NumberOfElements=\"2\" NodesPerElement=\"3\""), std::string::npos);
    EXPECT_NE(xml.find("Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\""), std::string::npos);
    EXPECT_NE(xml.find("Name=\"tension\" AttributeType=\"Scalar\" Center=\"Cell\""), std::string::npos);
    EXPECT_EQ(xmlProblem(slurp(writer.seriesPath())), "");
  }
}

TEST(SurfaceWriter, DistributedMarkersInRankOrder) {
  const auto dir = folder();
  // Each rank holds 2 markers (1-point cells) with global indices.
  const std::uint64_t first = exscan(2);
  std::vector<double> points, force;
  std::vector<std::int64_t> cells;
  for (std::uint64_t i = first; i < first + 2; ++i) {
    points.insert(points.end(), {double(i), 0.5, 0});
    force.insert(force.end(), {0, 0, -double(i)});
    cells.push_back(std::int64_t(i));
  }
  SurfaceWriter writer(dir, "markers", MPI_COMM_WORLD);
  auto frame = writer.frame(0, 0, SurfaceMesh{points, cells, 1});
  frame.pointData<double>("force", force, 3);
  frame.close();
  const H5File file = H5File::open(dir / "markers_00000000.h5", MPI_COMM_WORLD);
  EXPECT_EQ(file.shape("points"), (std::vector<std::uint64_t>{2 * std::uint64_t(size()), 3}));
  EXPECT_EQ(file.readMine<double>("points", 2), points);
  EXPECT_EQ(file.readMine<std::int64_t>("cells", 2), cells);
  EXPECT_EQ(file.readMine<double>("force", 2), force);
  if (rank() == 0) {
    const std::string xml = slurp(dir / "markers_00000000.xmf");
    EXPECT_NE(xml.find("TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(2 * size()) + "\""),
              std::string::npos);
    expectReferencesResolve(dir / "markers_00000000.xmf", 3);
  }
}

TEST(XmlCheck, CatchesBrokenXml) {
  EXPECT_EQ(xmlProblem("<a><b x=\"1\"/></a>"), "");
  EXPECT_NE(xmlProblem("<a><b></a>"), "");
  EXPECT_NE(xmlProblem("<a x=1></a>"), "");
  EXPECT_NE(xmlProblem("<a>"), "");
}

}  // namespace velarium::io::test
