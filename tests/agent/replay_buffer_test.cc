#include "aprl/agent/replay_buffer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "aprl/core/checksum.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kObsDim = 5;
constexpr int kActionDim = 3;

// Transition number i has every field derived from i, so a sampled column tells which transition it is.
void InsertNumbered(ReplayBuffer* buffer, int i) {
  float obs[kObsDim], action[kActionDim], next_obs[kObsDim];
  for (int k = 0; k < kObsDim; ++k) {
    obs[k] = 100.0f * i + k + 0.25f;
    next_obs[k] = obs[k] + 0.5f;
  }
  for (int k = 0; k < kActionDim; ++k) action[k] = -0.001f * i - 0.1f * k;
  buffer->Insert(obs, action, 0.5f * i, i % 3 == 0 ? 0.0f : 1.0f, next_obs);
}

// The number of the transition in column j, after checking all its fields belong to that one transition.
int NumberOf(const TransitionBatch& batch, int j) {
  const int i = static_cast<int>(std::lround((batch.observation(0, j) - 0.25f) / 100.0f));
  for (int k = 0; k < kObsDim; ++k) {
    EXPECT_EQ(batch.observation(k, j), 100.0f * i + k + 0.25f);
    EXPECT_EQ(batch.next_observation(k, j), batch.observation(k, j) + 0.5f);
  }
  for (int k = 0; k < kActionDim; ++k) EXPECT_EQ(batch.action(k, j), -0.001f * i - 0.1f * k);
  EXPECT_EQ(batch.reward(j), 0.5f * i);
  EXPECT_EQ(batch.mask(j), i % 3 == 0 ? 0.0f : 1.0f);
  return i;
}

std::vector<int> Numbers(const TransitionBatch& batch) {
  std::vector<int> numbers;
  for (int j = 0; j < batch.size(); ++j) numbers.push_back(NumberOf(batch, j));
  return numbers;
}

bool BitEqual(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

bool BitEqual(const TransitionBatch& a, const TransitionBatch& b) {
  return BitEqual(a.observation, b.observation) && BitEqual(a.action, b.action) &&
         BitEqual(a.reward, b.reward) && BitEqual(a.mask, b.mask) &&
         BitEqual(a.next_observation, b.next_observation);
}

TEST(ReplayBufferTest, StartsEmptyWithItsDimensions) {
  const ReplayBuffer buffer(10, kObsDim, kActionDim, 1);
  EXPECT_EQ(buffer.size(), 0);
  EXPECT_EQ(buffer.capacity(), 10);
  EXPECT_EQ(buffer.obs_dim(), kObsDim);
  EXPECT_EQ(buffer.action_dim(), kActionDim);
  EXPECT_EQ(buffer.total_inserted(), 0);
}

TEST(ReplayBufferTest, RejectsNonPositiveSizes) {
  EXPECT_THROW(ReplayBuffer(0, kObsDim, kActionDim, 1), std::invalid_argument);
  EXPECT_THROW(ReplayBuffer(10, 0, kActionDim, 1), std::invalid_argument);
  EXPECT_THROW(ReplayBuffer(10, kObsDim, -1, 1), std::invalid_argument);
}

TEST(ReplayBufferTest, SampleFromEmptyBufferIsAProgrammingError) {
  ReplayBuffer buffer(10, kObsDim, kActionDim, 1);
  TransitionBatch batch;
  EXPECT_THROW(buffer.Sample(4, &batch), std::logic_error);
}

TEST(ReplayBufferTest, RecentIsOldestFirstAndCappedAtSize) {
  ReplayBuffer buffer(10, kObsDim, kActionDim, 1);
  TransitionBatch batch;
  buffer.Recent(4, &batch);
  EXPECT_EQ(batch.size(), 0);
  for (int i = 0; i < 6; ++i) InsertNumbered(&buffer, i);
  buffer.Recent(4, &batch);
  EXPECT_EQ(Numbers(batch), (std::vector<int>{2, 3, 4, 5}));
  buffer.Recent(100, &batch);
  EXPECT_EQ(Numbers(batch), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  buffer.Recent(0, &batch);
  EXPECT_EQ(batch.size(), 0);
}

TEST(ReplayBufferTest, FullRingOverwritesTheOldest) {
  ReplayBuffer buffer(4, kObsDim, kActionDim, 1);
  for (int i = 0; i < 11; ++i) InsertNumbered(&buffer, i);
  EXPECT_EQ(buffer.size(), 4);
  EXPECT_EQ(buffer.total_inserted(), 11);
  TransitionBatch batch;
  buffer.Recent(4, &batch);
  EXPECT_EQ(Numbers(batch), (std::vector<int>{7, 8, 9, 10}));
  buffer.Recent(2, &batch);
  EXPECT_EQ(Numbers(batch), (std::vector<int>{9, 10}));
  buffer.Sample(500, &batch);
  const std::vector<int> numbers = Numbers(batch);
  EXPECT_EQ(std::set<int>(numbers.begin(), numbers.end()), (std::set<int>{7, 8, 9, 10}));
}

TEST(ReplayBufferTest, SampleReturnsOnlyStoredTransitions) {
  ReplayBuffer buffer(50, kObsDim, kActionDim, 3);
  for (int i = 0; i < 7; ++i) InsertNumbered(&buffer, i);
  TransitionBatch batch;
  buffer.Sample(1000, &batch);
  ASSERT_EQ(batch.size(), 1000);
  ASSERT_EQ(batch.observation.rows(), kObsDim);
  ASSERT_EQ(batch.action.rows(), kActionDim);
  for (const int i : Numbers(batch)) {
    EXPECT_GE(i, 0);
    EXPECT_LT(i, 7);
  }
}

TEST(ReplayBufferTest, SamplingIsUniform) {
  constexpr int kStored = 20;
  constexpr int kBatch = 256;
  constexpr int kBatches = 400;
  ReplayBuffer buffer(kStored, kObsDim, kActionDim, 12345);
  for (int i = 0; i < kStored + 7; ++i) InsertNumbered(&buffer, i);  // wrapped: slots hold 7 .. 26
  std::vector<int> counts(kStored, 0);
  TransitionBatch batch;
  for (int b = 0; b < kBatches; ++b) {
    buffer.Sample(kBatch, &batch);
    for (int j = 0; j < kBatch; ++j) {
      const int i = static_cast<int>(std::lround((batch.observation(0, j) - 0.25f) / 100.0f));
      ASSERT_GE(i, 7);
      ASSERT_LT(i, kStored + 7);
      ++counts[i - 7];
    }
  }
  const double expected = static_cast<double>(kBatch) * kBatches / kStored;
  double chi_square = 0.0;
  for (const int c : counts) chi_square += (c - expected) * (c - expected) / expected;
  // 19 degrees of freedom: P(chi^2 > 43.8) = 0.001. The seed is fixed, so this is deterministic.
  EXPECT_LT(chi_square, 43.8);
}

TEST(ReplayBufferTest, SampleReusesTheBatchStorage) {
  ReplayBuffer buffer(10, kObsDim, kActionDim, 1);
  for (int i = 0; i < 10; ++i) InsertNumbered(&buffer, i);
  TransitionBatch batch;
  buffer.Sample(32, &batch);
  const float* observation = batch.observation.data();
  const float* action = batch.action.data();
  const float* reward = batch.reward.data();
  const float* mask = batch.mask.data();
  const float* next_observation = batch.next_observation.data();
  for (int k = 0; k < 5; ++k) buffer.Sample(32, &batch);
  EXPECT_EQ(batch.observation.data(), observation);
  EXPECT_EQ(batch.action.data(), action);
  EXPECT_EQ(batch.reward.data(), reward);
  EXPECT_EQ(batch.mask.data(), mask);
  EXPECT_EQ(batch.next_observation.data(), next_observation);
}

TEST(ReplayBufferTest, SameSeedSameSamples) {
  ReplayBuffer a(10, kObsDim, kActionDim, 9), b(10, kObsDim, kActionDim, 9);
  for (int i = 0; i < 10; ++i) {
    InsertNumbered(&a, i);
    InsertNumbered(&b, i);
  }
  TransitionBatch batch_a, batch_b;
  a.Sample(64, &batch_a);
  b.Sample(64, &batch_b);
  EXPECT_TRUE(BitEqual(batch_a, batch_b));
}

class ReplayBufferFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("aprl_replay_buffer_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = dir_ / "replay.bin";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string ReadBytes() const {
    std::ifstream in(path_, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  void WriteBytes(const std::string& bytes) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  // The message of the InputError that Load throws, or a failure when it accepts the file.
  std::string LoadError() const {
    try {
      ReplayBuffer::Load(path_);
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path_.string()));
      return e.what();
    }
    ADD_FAILURE() << "Load accepted the file";
    return "";
  }

  fs::path dir_;
  fs::path path_;
};

TEST_F(ReplayBufferFileTest, RoundTripIsBitExactAndSamplingContinues) {
  ReplayBuffer original(7, kObsDim, kActionDim, 77);
  for (int i = 0; i < 12; ++i) InsertNumbered(&original, i);  // wrapped, write position 5
  TransitionBatch batch;
  original.Sample(13, &batch);  // advance the sampler before saving
  original.Save(path_);

  ReplayBuffer loaded = ReplayBuffer::Load(path_);
  EXPECT_EQ(loaded.size(), original.size());
  EXPECT_EQ(loaded.capacity(), original.capacity());
  EXPECT_EQ(loaded.obs_dim(), original.obs_dim());
  EXPECT_EQ(loaded.action_dim(), original.action_dim());
  EXPECT_EQ(loaded.total_inserted(), 12);
  TransitionBatch expected, actual;
  original.Recent(7, &expected);
  loaded.Recent(7, &actual);
  EXPECT_TRUE(BitEqual(expected, actual));
  for (int round = 0; round < 5; ++round) {
    original.Sample(64, &expected);
    loaded.Sample(64, &actual);
    ASSERT_TRUE(BitEqual(expected, actual)) << "round " << round;
  }
  // Inserting after the load continues the ring at the same place.
  InsertNumbered(&original, 12);
  InsertNumbered(&loaded, 12);
  original.Recent(7, &expected);
  loaded.Recent(7, &actual);
  EXPECT_TRUE(BitEqual(expected, actual));
  EXPECT_EQ(Numbers(actual), (std::vector<int>{6, 7, 8, 9, 10, 11, 12}));
}

TEST_F(ReplayBufferFileTest, PartlyFilledAndEmptyBuffersRoundTrip) {
  ReplayBuffer partly(100, kObsDim, kActionDim, 5);
  for (int i = 0; i < 3; ++i) InsertNumbered(&partly, i);
  partly.Save(path_);
  ReplayBuffer loaded = ReplayBuffer::Load(path_);
  EXPECT_EQ(loaded.size(), 3);
  EXPECT_EQ(loaded.capacity(), 100);
  TransitionBatch batch;
  loaded.Recent(10, &batch);
  EXPECT_EQ(Numbers(batch), (std::vector<int>{0, 1, 2}));

  ReplayBuffer(4, kObsDim, kActionDim, 5).Save(path_);
  ReplayBuffer empty = ReplayBuffer::Load(path_);
  EXPECT_EQ(empty.size(), 0);
  EXPECT_EQ(empty.capacity(), 4);
}

TEST_F(ReplayBufferFileTest, FileLayoutIsTheDocumentedOne) {
  ReplayBuffer buffer(6, kObsDim, kActionDim, 5);
  for (int i = 0; i < 4; ++i) InsertNumbered(&buffer, i);
  buffer.Save(path_);
  const std::string bytes = ReadBytes();
  // Only the stored rows are written: header, 4 rows of (2 * obs + action + 2) floats, checksum.
  EXPECT_EQ(bytes.size(), 80u + 4u * (2 * kObsDim + kActionDim + 2) * 4u + 4u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("APRLRB\0\0", 8));
  uint32_t version, obs_dim;
  uint64_t size;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&obs_dim, bytes.data() + 12, 4);
  std::memcpy(&size, bytes.data() + 24, 8);
  EXPECT_EQ(version, 1u);
  EXPECT_EQ(obs_dim, static_cast<uint32_t>(kObsDim));
  EXPECT_EQ(size, 4u);
  float first_observation;
  std::memcpy(&first_observation, bytes.data() + 80, 4);
  EXPECT_EQ(first_observation, 0.25f);
}

TEST_F(ReplayBufferFileTest, CorruptedByteFailsTheChecksum) {
  ReplayBuffer buffer(8, kObsDim, kActionDim, 5);
  for (int i = 0; i < 8; ++i) InsertNumbered(&buffer, i);
  buffer.Save(path_);
  const std::string good = ReadBytes();
  // A data byte, a byte of the sampler state, a header count, and the stored checksum itself.
  for (const size_t offset : {good.size() / 2, size_t{50}, size_t{20}, good.size() - 1}) {
    std::string bad = good;
    bad[offset] = static_cast<char>(bad[offset] ^ 0x10);
    WriteBytes(bad);
    EXPECT_THAT(LoadError(), HasSubstr("checksum")) << "offset " << offset;
  }
}

TEST_F(ReplayBufferFileTest, TruncatedFileIsRefused) {
  ReplayBuffer buffer(8, kObsDim, kActionDim, 5);
  for (int i = 0; i < 5; ++i) InsertNumbered(&buffer, i);
  buffer.Save(path_);
  const std::string good = ReadBytes();
  for (const size_t length : {size_t{0}, size_t{3}, size_t{10}, size_t{60}, size_t{83}, good.size() / 2,
                              good.size() - 4, good.size() - 1}) {
    WriteBytes(good.substr(0, length));
    EXPECT_THAT(LoadError(), HasSubstr("truncated")) << "length " << length;
  }
}

TEST_F(ReplayBufferFileTest, WrongVersionIsRefused) {
  ReplayBuffer(8, kObsDim, kActionDim, 5).Save(path_);
  std::string bytes = ReadBytes();
  const uint32_t version = 2;
  std::memcpy(bytes.data() + 8, &version, 4);
  WriteBytes(bytes);
  EXPECT_THAT(LoadError(), HasSubstr("version 2"));
}

TEST_F(ReplayBufferFileTest, WrongMagicIsRefused) {
  ReplayBuffer(8, kObsDim, kActionDim, 5).Save(path_);
  std::string bytes = ReadBytes();
  bytes[0] = 'X';
  WriteBytes(bytes);
  EXPECT_THAT(LoadError(), HasSubstr("magic"));
}

TEST_F(ReplayBufferFileTest, TrailingBytesAreRefused) {
  ReplayBuffer(8, kObsDim, kActionDim, 5).Save(path_);
  WriteBytes(ReadBytes() + "extra");
  EXPECT_THAT(LoadError(), HasSubstr("length mismatch"));
}

TEST_F(ReplayBufferFileTest, InconsistentHeaderWithValidChecksumIsRefused) {
  ReplayBuffer buffer(8, kObsDim, kActionDim, 5);
  for (int i = 0; i < 3; ++i) InsertNumbered(&buffer, i);
  buffer.Save(path_);
  std::string bytes = ReadBytes();
  const uint64_t write_position = 8;  // past the last slot
  std::memcpy(bytes.data() + 32, &write_position, 8);
  const uint32_t crc = crc32c::Value(bytes.data(), bytes.size() - 4);
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  WriteBytes(bytes);
  EXPECT_THAT(LoadError(), HasSubstr("inconsistent header"));
}

TEST_F(ReplayBufferFileTest, MissingFileIsRefused) { EXPECT_THAT(LoadError(), HasSubstr("No such file")); }

TEST_F(ReplayBufferFileTest, SaveReplacesAnOlderFile) {
  ReplayBuffer first(8, kObsDim, kActionDim, 5);
  for (int i = 0; i < 8; ++i) InsertNumbered(&first, i);
  first.Save(path_);
  ReplayBuffer second(3, kObsDim, kActionDim, 5);
  InsertNumbered(&second, 42);
  second.Save(path_);
  ReplayBuffer loaded = ReplayBuffer::Load(path_);
  TransitionBatch batch;
  loaded.Recent(8, &batch);
  EXPECT_EQ(Numbers(batch), (std::vector<int>{42}));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
}

}  // namespace
}  // namespace aprl
