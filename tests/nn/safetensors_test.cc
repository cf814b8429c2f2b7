#include "aprl/nn/safetensors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "aprl/core/error.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class SafetensorsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("aprl_safetensors_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = dir_ / "model.safetensors";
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
  // A hand-made file: the given header text (unpadded) followed by `data_bytes` zero bytes.
  void WriteFile(const std::string& header, size_t data_bytes) const {
    const uint64_t n = header.size();
    std::string bytes(reinterpret_cast<const char*>(&n), 8);
    WriteBytes(bytes + header + std::string(data_bytes, '\0'));
  }
  std::string LoadError() const {
    try {
      LoadSafetensors(path_);
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path_.string()));
      return e.what();
    }
    ADD_FAILURE() << "LoadSafetensors accepted the file";
    return "";
  }

  fs::path dir_;
  fs::path path_;
};

bool BitEqual(const Tensor& a, const Tensor& b) {
  return a.shape == b.shape && a.data.size() == b.data.size() &&
         std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

TensorMap ExampleTensors() {
  TensorMap tensors;
  tensors["0.weight"] = {
      {2, 3},
      {1.5f, -0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
       std::numeric_limits<float>::denorm_min(), -3.25e-20f}};
  tensors["0.bias"] = {{3}, {0.1f, 0.2f, 0.3f}};
  tensors["scalar"] = {{}, {42.0f}};
  tensors["empty"] = {{0, 4}, {}};
  tensors["cube"] = {{2, 2, 2}, {1, 2, 3, 4, 5, 6, 7, 8}};
  return tensors;
}

TEST_F(SafetensorsTest, RoundTripIsBitExact) {
  const TensorMap tensors = ExampleTensors();
  SaveSafetensors(path_, tensors);
  std::map<std::string, std::string> metadata = {{"stale", "entry"}};
  const TensorMap loaded = LoadSafetensors(path_, &metadata);
  ASSERT_EQ(loaded.size(), tensors.size());
  for (const auto& [name, tensor] : tensors) {
    ASSERT_TRUE(loaded.count(name)) << name;
    EXPECT_TRUE(BitEqual(loaded.at(name), tensor)) << name;
  }
  EXPECT_TRUE(metadata.empty());
}

TEST_F(SafetensorsTest, MetadataRoundTrip) {
  const std::map<std::string, std::string> metadata = {
      {"format", "pt"}, {"step", "12000"}, {"note", "quotes \" and unicode \xc3\xa9"}, {"", "empty key"}};
  SaveSafetensors(path_, {{"w", {{1}, {1.0f}}}}, metadata);
  std::map<std::string, std::string> loaded;
  LoadSafetensors(path_, &loaded);
  EXPECT_EQ(loaded, metadata);
}

TEST_F(SafetensorsTest, LayoutFollowsTheFormat) {
  SaveSafetensors(path_, ExampleTensors(), {{"k", "v"}});
  const std::string bytes = ReadBytes();
  uint64_t n;
  std::memcpy(&n, bytes.data(), 8);
  EXPECT_EQ(n % 8, 0u);
  ASSERT_LE(8 + n, bytes.size());
  EXPECT_EQ(bytes[8], '{');
  const nlohmann::json header = nlohmann::json::parse(bytes.substr(8, n));
  EXPECT_EQ(header["__metadata__"]["k"], "v");
  // Data in name order, back to back, covering the whole data section.
  uint64_t offset = 0;
  for (const auto& [name, tensor] : ExampleTensors()) {
    EXPECT_EQ(header[name]["dtype"], "F32");
    EXPECT_EQ(header[name]["shape"].get<std::vector<int64_t>>(), tensor.shape);
    EXPECT_EQ(header[name]["data_offsets"][0].get<uint64_t>(), offset) << name;
    offset += tensor.data.size() * 4;
    EXPECT_EQ(header[name]["data_offsets"][1].get<uint64_t>(), offset) << name;
  }
  EXPECT_EQ(8 + n + offset, bytes.size());
  float bias0;
  std::memcpy(&bias0, bytes.data() + 8 + n, 4);  // "0.bias" sorts first
  EXPECT_EQ(bias0, 0.1f);
}

TEST_F(SafetensorsTest, EmptyMapRoundTrips) {
  SaveSafetensors(path_, {});
  EXPECT_TRUE(LoadSafetensors(path_).empty());
}

TEST_F(SafetensorsTest, SaveRejectsInconsistentTensors) {
  EXPECT_THROW(SaveSafetensors(path_, {{"w", {{2, 3}, {1, 2, 3}}}}), std::invalid_argument);
  EXPECT_THROW(SaveSafetensors(path_, {{"w", {{-1}, {}}}}), std::invalid_argument);
  EXPECT_THROW(SaveSafetensors(path_, {{"__metadata__", {{1}, {1}}}}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(SafetensorsTest, MissingFileIsRefused) { EXPECT_THAT(LoadError(), HasSubstr("No such file")); }

TEST_F(SafetensorsTest, TooShortOrBadHeaderLengthIsRefused) {
  WriteBytes("abc");
  EXPECT_THAT(LoadError(), HasSubstr("too short"));
  WriteFile("{}", 0);
  std::string bytes = ReadBytes();
  bytes[0] = 100;  // header length 100 in a 10-byte file
  WriteBytes(bytes);
  EXPECT_THAT(LoadError(), HasSubstr("bad header length"));
  SaveSafetensors(path_, ExampleTensors());
  WriteBytes(ReadBytes().substr(0, 20));  // truncated inside the header
  EXPECT_THAT(LoadError(), HasSubstr("bad header length"));
}

TEST_F(SafetensorsTest, JsonErrorsAreRefused) {
  WriteFile(R"({"w": {"dtype": "F32", "shape": [1], )", 4);
  EXPECT_THAT(LoadError(), HasSubstr("JSON"));
  WriteFile(R"([1, 2])", 0);
  EXPECT_THAT(LoadError(), HasSubstr("not an object"));
  WriteFile(R"({"w": {"dtype": "F32", "shape": [1]}})", 4);
  EXPECT_THAT(LoadError(), HasSubstr("missing \"data_offsets\""));
  WriteFile(R"({"w": {"dtype": "F32", "shape": [-1], "data_offsets": [0, 4]}})", 4);
  EXPECT_THAT(LoadError(), HasSubstr("non-negative"));
  WriteFile(R"({"w": {"dtype": "F32", "shape": [1], "data_offsets": [0]}})", 4);
  EXPECT_THAT(LoadError(), HasSubstr("pair"));
  WriteFile(R"({"__metadata__": {"a": 1}})", 0);
  EXPECT_THAT(LoadError(), HasSubstr("__metadata__"));
}

TEST_F(SafetensorsTest, DtypeOtherThanF32IsRefused) {
  WriteFile(R"({"w": {"dtype": "F16", "shape": [2], "data_offsets": [0, 4]}})", 4);
  EXPECT_THAT(LoadError(), HasSubstr("dtype F16"));
}

TEST_F(SafetensorsTest, OffsetsOutOfRangeAreRefused) {
  WriteFile(R"({"w": {"dtype": "F32", "shape": [2], "data_offsets": [0, 8]}})", 4);
  EXPECT_THAT(LoadError(), HasSubstr("out of range"));
  WriteFile(R"({"w": {"dtype": "F32", "shape": [0], "data_offsets": [8, 4]}})", 8);
  EXPECT_THAT(LoadError(), HasSubstr("out of range"));
}

TEST_F(SafetensorsTest, OverlappingTensorsAreRefused) {
  WriteFile(R"({"a": {"dtype": "F32", "shape": [2], "data_offsets": [0, 8]},)"
            R"( "b": {"dtype": "F32", "shape": [2], "data_offsets": [4, 12]}})",
            12);
  EXPECT_THAT(LoadError(), HasSubstr("overlap"));
}

TEST_F(SafetensorsTest, ShapeNotMatchingBytesIsRefused) {
  WriteFile(R"({"w": {"dtype": "F32", "shape": [3], "data_offsets": [0, 8]}})", 8);
  EXPECT_THAT(LoadError(), HasSubstr("does not match"));
  // A shape whose element count overflows must not wrap around to a matching size.
  WriteFile(R"({"w": {"dtype": "F32", "shape": [4611686018427387904, 4], "data_offsets": [0, 0]}})", 0);
  EXPECT_THAT(LoadError(), HasSubstr("does not match"));
}

TEST_F(SafetensorsTest, UnpaddedHeaderFromOtherWritersIsAccepted) {
  const float values[2] = {3.5f, -1.0f};
  WriteFile(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", 0);
  std::string bytes = ReadBytes();
  bytes.append(reinterpret_cast<const char*>(values), sizeof(values));
  WriteBytes(bytes);
  const TensorMap loaded = LoadSafetensors(path_);
  EXPECT_EQ(loaded.at("w").data, (std::vector<float>{3.5f, -1.0f}));
}

// Python that knows only json and numpy checks our file and writes one back: proof that Python users can
// open our checkpoints without aprl, and that we read files we did not write.
constexpr char kPythonCheck[] = R"PY(
import json, sys
import numpy as np

def read(path):
    raw = open(path, "rb").read()
    n = int.from_bytes(raw[:8], "little")
    header = json.loads(raw[8:8 + n])
    meta = header.pop("__metadata__", {})
    data = raw[8 + n:]
    out = {}
    for name, info in header.items():
        assert info["dtype"] == "F32", info
        b, e = info["data_offsets"]
        out[name] = np.frombuffer(data[b:e], dtype="<f4").reshape(info["shape"])
    return out, meta

tensors, meta = read(sys.argv[1])
assert meta == {"producer": "aprl", "step": "7"}, meta
assert sorted(tensors) == ["bias", "weight"], sorted(tensors)
expected = (np.arange(12, dtype=np.float32) * np.float32(0.25) - np.float32(1)).reshape(3, 4)
assert tensors["weight"].shape == (3, 4) and np.array_equal(tensors["weight"], expected), tensors["weight"]
assert np.array_equal(tensors["bias"], np.array([0.5, -2.0, 8.0], dtype=np.float32)), tensors["bias"]

x = (np.arange(6, dtype="<f4") * np.float32(1.5)).reshape(2, 3)
header = json.dumps({"x": {"dtype": "F32", "shape": [2, 3], "data_offsets": [0, x.nbytes]},
                     "__metadata__": {"written_by": "python"}}).encode()
with open(sys.argv[2], "wb") as f:
    f.write(len(header).to_bytes(8, "little") + header + x.tobytes())
print("ok")
)PY";

std::string FindPythonWithNumpy() {
  for (const std::string candidate : {"/usr/bin/python3", "python3"}) {
    if (std::system((candidate + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0) return candidate;
  }
  return "";
}

TEST_F(SafetensorsTest, PythonWithJsonAndNumpyReadsAndWritesTheFormat) {
  const std::string python = FindPythonWithNumpy();
  if (python.empty())
    GTEST_SKIP() << "no python3 with numpy found (tried /usr/bin/python3 and python3 on PATH)";
  TensorMap tensors;
  tensors["weight"].shape = {3, 4};
  for (int i = 0; i < 12; ++i) tensors["weight"].data.push_back(0.25f * i - 1.0f);
  tensors["bias"] = {{3}, {0.5f, -2.0f, 8.0f}};
  SaveSafetensors(path_, tensors, {{"producer", "aprl"}, {"step", "7"}});

  const fs::path script = dir_ / "check.py";
  const fs::path from_python = dir_ / "from_python.safetensors";
  const fs::path log = dir_ / "python.log";
  std::ofstream(script) << kPythonCheck;
  const std::string command = python + " '" + script.string() + "' '" + path_.string() + "' '" +
                              from_python.string() + "' > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log_in(log);
  const std::string output((std::istreambuf_iterator<char>(log_in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 0) << output;
  EXPECT_THAT(output, HasSubstr("ok"));

  std::map<std::string, std::string> metadata;
  const TensorMap loaded = LoadSafetensors(from_python, &metadata);
  EXPECT_EQ(metadata, (std::map<std::string, std::string>{{"written_by", "python"}}));
  EXPECT_EQ(loaded.at("x").shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(loaded.at("x").data, (std::vector<float>{0.0f, 1.5f, 3.0f, 4.5f, 6.0f, 7.5f}));
}

}  // namespace
}  // namespace aprl
