// Checkpoints read back bitwise, by block id, whatever the distribution of
// blocks when reading; bad --restart files are input errors.
#include "io/hdf5/checkpoint_reader.hpp"
#include "io/hdf5/checkpoint_writer.hpp"
#include "io/input_error.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <random>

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

std::filesystem::path folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::current_path() / "io_checkpoint_tmp" /
             (std::string(info->name()) + ".np" + std::to_string(size()));
  if (rank() == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

// Block `id`'s values, the same on every rank: awkward doubles, not round ones.
std::vector<double> blockValues(std::int64_t id, std::size_t count) {
  std::mt19937_64 random(static_cast<unsigned long long>(id));
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v(count);
  for (auto& x : v) x = u(random) * 1e-3;
  return v;
}

}  // namespace

TEST(Checkpoint, BlocksReadBackBitwiseByIdInAnyOrder) {
  const auto file = folder() / "checkpoint.h5";
  const std::size_t row = 19 * 2 * 2 * 2;
  std::vector<std::int64_t> mine;
  for (int k = 0; k < 3; ++k) mine.push_back(100 + 2 * k + rank());  // interleaved between ranks
  std::vector<double> data;
  for (auto id : mine) {
    const auto v = blockValues(id, row);
    data.insert(data.end(), v.begin(), v.end());
  }
  const std::vector<double> membrane{1.0 / 3.0, 2.0 / 7.0, -1e-300};
  {
    CheckpointWriter cp(file, MPI_COMM_WORLD, 1234, 0.0625, "fluid:\n  dx: 0.01\n");
    cp.blockIds(mine);
    cp.blocks<double>("populations", data, {19, 2, 2, 2});
    cp.replicated<double>("membrane/displacement", membrane);
    cp.close();
  }
  const CheckpointReader in(file, MPI_COMM_WORLD);
  EXPECT_EQ(in.step(), 1234);
  EXPECT_EQ(in.time(), 0.0625);
  EXPECT_EQ(in.caseYaml(), "fluid:\n  dx: 0.01\n");
  ASSERT_EQ(in.blockIds().size(), 3u * size());
  // Every rank reads every block, last id first: another distribution.
  std::vector<std::int64_t> all = in.blockIds();
  std::sort(all.rbegin(), all.rend());
  const auto back = in.blocks<double>("populations", all);
  ASSERT_EQ(back.size(), all.size() * row);
  for (std::size_t b = 0; b < all.size(); ++b) {
    const auto expected = blockValues(all[b], row);
    EXPECT_EQ(std::memcmp(back.data() + b * row, expected.data(), row * sizeof(double)), 0) << "block " << all[b];
  }
  const auto u = in.replicated<double>("membrane/displacement");
  EXPECT_EQ(std::memcmp(u.data(), membrane.data(), membrane.size() * sizeof(double)), 0);
  EXPECT_THROW(in.blocks<double>("populations", std::vector<std::int64_t>{7}), std::runtime_error);
}

TEST(Checkpoint, BadRestartFilesAreInputErrors) {
  const auto dir = folder();
  try {
    CheckpointReader(dir / "absent.h5", MPI_COMM_WORLD);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.h5: checkpoint not found"), std::string::npos);
  }
  {
    H5File other = H5File::create(dir / "other.h5", MPI_COMM_WORLD);
    other.close();
  }
  EXPECT_THROW(CheckpointReader(dir / "other.h5", MPI_COMM_WORLD), InputError);
}

}  // namespace velarium::io::test
