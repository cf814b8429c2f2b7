// Named float32 tensors in the safetensors format, the checkpoint format of our networks, so that Python
// (numpy, torch, the safetensors package) can open them: u64 header length, JSON header, raw data.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace aprl {

struct Tensor {
  std::vector<int64_t> shape;  // row-major dimensions; empty for a scalar (one element)
  std::vector<float> data;     // product of shape elements, row-major
};

using TensorMap = std::map<std::string, Tensor>;

// Writes `tensors` (data in name order) and string `metadata` ("__metadata__") atomically to `path`.
// Throws std::invalid_argument for a tensor whose shape does not match its data, a negative dimension or the
// reserved name "__metadata__"; std::runtime_error when the file cannot be written.
void SaveSafetensors(const std::filesystem::path& path, const TensorMap& tensors,
                     const std::map<std::string, std::string>& metadata = {});

// Reads every tensor of a safetensors file, and its metadata into `metadata` when given. Throws
// aprl::InputError naming the file and the reason for a missing or malformed file: bad header length, JSON
// errors, a dtype other than F32, offsets out of range or overlapping, a shape that does not match its bytes.
TensorMap LoadSafetensors(const std::filesystem::path& path,
                          std::map<std::string, std::string>* metadata = nullptr);

}  // namespace aprl
