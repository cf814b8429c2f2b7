#include "aprl/train/checkpoint_store.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aprl/core/checksum.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A fresh run folder per test, so tests never see each other's checkpoints.
fs::path FreshRunDir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(testing::TempDir()) / "checkpoint_store_test" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// What a trainer writes: two files whose content depends on the step.
auto Writer(int64_t step) {
  return [step](const fs::path& folder) {
    WriteText(folder / "agent.safetensors",
              "weights of step " + std::to_string(step) + std::string(100, 'w'));
    WriteText(folder / "state.json", "{\"step\": " + std::to_string(step) + "}");
  };
}

std::vector<std::string> Names(const std::vector<fs::path>& paths) {
  std::vector<std::string> names;
  for (const auto& p : paths) names.push_back(p.filename().string());
  return names;
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string VerifyError(const fs::path& checkpoint) {
  try {
    CheckpointStore::Verify(checkpoint);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointStoreTest, SaveListVerifyLatest) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run);
  const fs::path saved = store.Save(10, Writer(10));
  EXPECT_EQ(saved, run / "checkpoints" / "step_0000000010");
  EXPECT_THAT(Names(store.List()), ElementsAre("step_0000000010"));
  EXPECT_NO_THROW(CheckpointStore::Verify(saved));
  std::vector<std::string> warnings;
  EXPECT_EQ(store.LatestValid([&](const std::string& w) { warnings.push_back(w); }), saved);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(CheckpointStore::StepOf(saved), 10);

  const nlohmann::json manifest = nlohmann::json::parse(ReadText(saved / "manifest.json"));
  EXPECT_EQ(manifest["format"], "aprl-checkpoint-1");
  EXPECT_EQ(manifest["step"], 10);
  ASSERT_EQ(manifest["files"].size(), 2u);
  const std::string weights = ReadText(saved / "agent.safetensors");
  EXPECT_EQ(manifest["files"]["agent.safetensors"]["bytes"], weights.size());
  EXPECT_EQ(manifest["files"]["agent.safetensors"]["crc32c"], crc32c::Value(weights.data(), weights.size()));
  EXPECT_THAT(Entries(run / "checkpoints"), ElementsAre("step_0000000010"));  // no temporaries left
}

TEST(CheckpointStoreTest, EmptyRunHasNoCheckpoint) {
  CheckpointStore store(FreshRunDir());
  EXPECT_TRUE(store.List().empty());
  int warnings = 0;
  EXPECT_EQ(store.LatestValid([&](const std::string&) { ++warnings; }), std::nullopt);
  EXPECT_EQ(warnings, 0);
}

TEST(CheckpointStoreTest, KeepsTheNewestTwo) {
  CheckpointStore store(FreshRunDir(), 2);
  for (int64_t step : {100, 200, 300}) store.Save(step, Writer(step));
  EXPECT_THAT(Names(store.List()), ElementsAre("step_0000000200", "step_0000000300"));
}

TEST(CheckpointStoreTest, StepNamesSortByStep) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run, 10);
  for (int64_t step : {9, 10, 100, 12345678}) store.Save(step, Writer(step));
  std::vector<std::string> names = Entries(run / "checkpoints");  // plain name order, as `ls` shows them
  EXPECT_THAT(names, ElementsAre("step_0000000009", "step_0000000010", "step_0000000100", "step_0012345678"));
  EXPECT_EQ(Names(store.List()), names);
  EXPECT_EQ(CheckpointStore::StepOf(run / "checkpoints" / "step_0012345678"), 12345678);
  EXPECT_EQ(CheckpointStore::StepOf("runs/a/checkpoints/step_0000000042/"), 42);
  EXPECT_THROW(CheckpointStore::StepOf("runs/a/checkpoints/latest"), InputError);
  EXPECT_THROW(CheckpointStore::StepOf("step_-5"), InputError);
}

TEST(CheckpointStoreTest, StepsPastTenDigitsStillListInOrder) {
  CheckpointStore store(FreshRunDir(), 2);
  for (int64_t step : {9999999999, 10000000000}) store.Save(step, Writer(step));
  EXPECT_THAT(Names(store.List()), ElementsAre("step_9999999999", "step_10000000000"));
  EXPECT_EQ(store.LatestValid(nullptr)->filename(), "step_10000000000");
}

TEST(CheckpointStoreTest, SavingTheSameStepReplacesIt) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run);
  store.Save(5, [](const fs::path& f) { WriteText(f / "a", "old"); });
  const fs::path saved = store.Save(5, [](const fs::path& f) { WriteText(f / "a", "new content"); });
  EXPECT_EQ(ReadText(saved / "a"), "new content");
  EXPECT_NO_THROW(CheckpointStore::Verify(saved));
  EXPECT_THAT(Entries(run / "checkpoints"), ElementsAre("step_0000000005"));
}

TEST(CheckpointStoreTest, SaveDropsCheckpointsFromAnAbandonedFuture) {
  // Resumed from step 10 (say step 20 was damaged): the new history's step 15 must not sit below 20 and 30.
  CheckpointStore store(FreshRunDir(), 3);
  for (int64_t step : {10, 20, 30}) store.Save(step, Writer(step));
  store.Save(15, Writer(15));
  EXPECT_THAT(Names(store.List()), ElementsAre("step_0000000010", "step_0000000015"));
}

struct Damage {
  std::string name;
  std::function<void(const fs::path&)> apply;
  std::string reason;
};

void PrintTo(const Damage& damage, std::ostream* os) { *os << damage.name; }

class CheckpointDamageTest : public testing::TestWithParam<Damage> {};

TEST_P(CheckpointDamageTest, RefusedWithReasonAndFallsBack) {
  CheckpointStore store(FreshRunDir(), 2);
  const fs::path older = store.Save(1000, Writer(1000));
  const fs::path newer = store.Save(2000, Writer(2000));
  GetParam().apply(newer);

  const std::string error = VerifyError(newer);
  EXPECT_THAT(error, HasSubstr("checkpoint " + newer.string() + ": "));
  EXPECT_THAT(error, HasSubstr(GetParam().reason));

  std::vector<std::string> warnings;
  EXPECT_EQ(store.LatestValid([&](const std::string& w) { warnings.push_back(w); }), older);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("refusing checkpoint " + newer.string() + ": " + GetParam().reason));
  EXPECT_THAT(warnings[0], HasSubstr("; trying the previous one"));
  EXPECT_NO_THROW(CheckpointStore::Verify(older));
}

void FlipByte(const fs::path& file, std::streamoff at) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(at);
  const char c = static_cast<char>(f.get());
  f.seekp(at);
  f.put(static_cast<char>(c ^ 0x01));
}

INSTANTIATE_TEST_SUITE_P(
    Damages, CheckpointDamageTest,
    testing::Values(
        Damage{"CorruptedByte", [](const fs::path& c) { FlipByte(c / "agent.safetensors", 7); },
               "agent.safetensors checksum mismatch"},
        Damage{"TruncatedFile", [](const fs::path& c) { fs::resize_file(c / "agent.safetensors", 20); },
               "agent.safetensors truncated (20 of"},
        Damage{"GrownFile", [](const fs::path& c) { std::ofstream(c / "state.json", std::ios::app) << "x"; },
               "state.json size mismatch"},
        Damage{"MissingManifest", [](const fs::path& c) { fs::remove(c / "manifest.json"); },
               "manifest.json missing"},
        Damage{"MissingFile", [](const fs::path& c) { fs::remove(c / "state.json"); }, "state.json missing"},
        Damage{"UnparseableManifest",
               [](const fs::path& c) { WriteText(c / "manifest.json", "{\"format\": "); },
               "manifest.json unreadable"},
        Damage{"WrongFormat",
               [](const fs::path& c) {
                 WriteText(c / "manifest.json", R"({"format": "other-2", "step": 2000, "files": {}})");
               },
               "manifest.json has format \"other-2\""},
        Damage{"StepDisagreesWithName",
               [](const fs::path& c) {
                 WriteText(c / "manifest.json", R"({"format": "aprl-checkpoint-1", "step": 7, "files": {}})");
               },
               "manifest.json says step 7"},
        Damage{"EscapingFileName",
               [](const fs::path& c) {
                 WriteText(c / "manifest.json", R"({"format": "aprl-checkpoint-1", "step": 2000,
                                                    "files": {"../x": {"bytes": 0, "crc32c": 0}}})");
               },
               "manifest.json lists an invalid file name \"../x\""}),
    [](const testing::TestParamInfo<Damage>& info) { return info.param.name; });

TEST(CheckpointStoreTest, AllDamagedGivesNothingAndOneWarningEach) {
  CheckpointStore store(FreshRunDir(), 2);
  for (int64_t step : {1, 2}) fs::remove(store.Save(step, Writer(step)) / "manifest.json");
  std::vector<std::string> warnings;
  EXPECT_EQ(store.LatestValid([&](const std::string& w) { warnings.push_back(w); }), std::nullopt);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], HasSubstr("step_0000000002"));
  EXPECT_THAT(warnings[1], HasSubstr("step_0000000001"));
}

TEST(CheckpointStoreTest, ThrowingWriterLeavesOldCheckpointsAlone) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run, 1);
  const fs::path old = store.Save(1, Writer(1));
  EXPECT_THROW(store.Save(2,
                          [](const fs::path& folder) {
                            WriteText(folder / "agent.safetensors", "half");
                            throw std::runtime_error("disk full while writing agent.safetensors");
                          }),
               std::runtime_error);
  // keep = 1 would have removed step 1 had the new one been published.
  EXPECT_THAT(Entries(run / "checkpoints"), ElementsAre("step_0000000001"));
  EXPECT_NO_THROW(CheckpointStore::Verify(old));
  EXPECT_EQ(store.LatestValid(nullptr), old);
}

TEST(CheckpointStoreTest, ThrowingWriterOverTheSameStepKeepsTheOldOne) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run);
  const fs::path old = store.Save(3, Writer(3));
  EXPECT_THROW(store.Save(3, [](const fs::path&) { throw std::runtime_error("no"); }), std::runtime_error);
  EXPECT_THAT(Entries(run / "checkpoints"), ElementsAre("step_0000000003"));
  EXPECT_NO_THROW(CheckpointStore::Verify(old));
}

TEST(CheckpointStoreTest, WriterMayOnlyLeavePlainFiles) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run);
  try {
    store.Save(4, [](const fs::path& folder) { fs::create_directory(folder / "nested"); });
    ADD_FAILURE() << "a subfolder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("nested"));
  }
  EXPECT_THROW(store.Save(4, [](const fs::path& f) { WriteText(f / "manifest.json", "{}"); }),
               std::runtime_error);
  EXPECT_TRUE(Entries(run / "checkpoints").empty());
}

TEST(CheckpointStoreTest, LeftoverTemporaryIsIgnoredThenRemoved) {
  const fs::path run = FreshRunDir();
  CheckpointStore store(run);
  // What a crash in the middle of Save leaves: a half-written folder, maybe even with a manifest.
  const fs::path leftover = run / "checkpoints" / ".tmp_step_9000_12345";
  fs::create_directories(leftover);
  WriteText(leftover / "agent.safetensors", "partial");
  EXPECT_TRUE(store.List().empty());
  EXPECT_EQ(store.LatestValid(nullptr), std::nullopt);

  store.Save(10, Writer(10));
  EXPECT_THAT(Entries(run / "checkpoints"), ElementsAre("step_0000000010"));
}

TEST(CheckpointStoreTest, CheckpointMovedAsideByACrashIsRestored) {
  // A crash while replacing step 4: the old step 4 was renamed aside and the new one never arrived.
  const fs::path run = FreshRunDir();
  CheckpointStore store(run, 3);
  const fs::path step4 = store.Save(4, Writer(4));
  fs::rename(step4, run / "checkpoints" / ".tmp_old_step_0000000004_777");
  store.Save(5, Writer(5));
  EXPECT_THAT(Entries(run / "checkpoints"), ElementsAre("step_0000000004", "step_0000000005"));
  EXPECT_NO_THROW(CheckpointStore::Verify(step4));
}

TEST(CheckpointStoreTest, RejectsBadArguments) {
  const fs::path run = FreshRunDir();
  EXPECT_THROW(CheckpointStore(run, 0), std::invalid_argument);
  CheckpointStore store(run);
  EXPECT_THROW(store.Save(-1, Writer(-1)), std::invalid_argument);
  EXPECT_THAT(VerifyError(run / "checkpoints" / "step_0000000001"), HasSubstr("folder missing"));
}

}  // namespace
}  // namespace aprl
