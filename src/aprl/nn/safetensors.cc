#include "aprl/nn/safetensors.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

// The format is little-endian; copying host floats and integers verbatim is only correct on such hosts.
static_assert(std::endian::native == std::endian::little, "the safetensors format is little-endian");

constexpr char kMetadataKey[] = "__metadata__";
// The reference implementation refuses larger headers too; it bounds what a corrupted length can make us
// read.
constexpr uint64_t kMaxHeaderBytes = 100'000'000;

// The element count of `shape`, or -1 when a dimension is negative or the product overflows.
int64_t ElementCount(const std::vector<int64_t>& shape) {
  int64_t count = 1;
  for (const int64_t dim : shape) {
    if (dim < 0 || __builtin_mul_overflow(count, dim, &count)) return -1;
  }
  return count;
}

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string text = "[";
  for (size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

[[noreturn]] void Refuse(const std::filesystem::path& path, const std::string& reason) {
  throw InputError("cannot load safetensors file " + path.string() + ": " + reason);
}

std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Refuse(path, std::generic_category().message(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) Refuse(path, "read failed");
  return bytes;
}

// A non-negative JSON integer that fits int64, or -1.
int64_t AsCount(const nlohmann::json& value) {
  if (!value.is_number_unsigned()) return -1;
  const uint64_t v = value.get<uint64_t>();
  return v > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()) ? -1 : static_cast<int64_t>(v);
}

struct Entry {
  std::string name;
  int64_t begin;
  int64_t end;
};

// Checks one header entry and returns its tensor's shape and byte range.
Entry ParseEntry(const std::filesystem::path& path, const std::string& name, const nlohmann::json& info,
                 int64_t data_bytes, Tensor* tensor) {
  const std::string where = "tensor \"" + name + "\": ";
  if (!info.is_object()) Refuse(path, where + "header entry is not an object");
  for (const char* key : {"dtype", "shape", "data_offsets"}) {
    if (!info.contains(key)) Refuse(path, where + "missing \"" + key + "\"");
  }
  const nlohmann::json& dtype = info["dtype"];
  if (!dtype.is_string()) Refuse(path, where + "dtype is not a string");
  if (dtype.get<std::string>() != "F32") {
    Refuse(path, where + "dtype " + dtype.get<std::string>() + " is not supported (only F32)");
  }
  const nlohmann::json& shape = info["shape"];
  if (!shape.is_array()) Refuse(path, where + "shape is not an array");
  for (const nlohmann::json& dim : shape) {
    const int64_t d = AsCount(dim);
    if (d < 0)
      Refuse(path, where + "shape " + shape.dump() + " has an entry that is not a non-negative integer");
    tensor->shape.push_back(d);
  }
  const nlohmann::json& offsets = info["data_offsets"];
  if (!offsets.is_array() || offsets.size() != 2 || AsCount(offsets[0]) < 0 || AsCount(offsets[1]) < 0) {
    Refuse(path, where + "data_offsets " + offsets.dump() + " is not a pair of non-negative integers");
  }
  const Entry entry{name, AsCount(offsets[0]), AsCount(offsets[1])};
  if (entry.begin > entry.end || entry.end > data_bytes) {
    Refuse(path, where + "data_offsets " + offsets.dump() + " out of range (the data section has " +
                     std::to_string(data_bytes) + " bytes)");
  }
  const int64_t count = ElementCount(tensor->shape);
  int64_t bytes = -1;
  if (count < 0 || __builtin_mul_overflow(count, static_cast<int64_t>(sizeof(float)), &bytes) ||
      bytes != entry.end - entry.begin) {
    Refuse(path, where + "shape " + ShapeText(tensor->shape) + " of F32 does not match the " +
                     std::to_string(entry.end - entry.begin) + " bytes of data_offsets " + offsets.dump());
  }
  return entry;
}

}  // namespace

void SaveSafetensors(const std::filesystem::path& path, const TensorMap& tensors,
                     const std::map<std::string, std::string>& metadata) {
  nlohmann::json header = nlohmann::json::object();
  int64_t offset = 0;
  for (const auto& [name, tensor] : tensors) {
    if (name == kMetadataKey)
      throw std::invalid_argument("safetensors: the tensor name __metadata__ is reserved");
    if (ElementCount(tensor.shape) != static_cast<int64_t>(tensor.data.size())) {
      throw std::invalid_argument("safetensors: tensor \"" + name + "\" has shape " +
                                  ShapeText(tensor.shape) + " but " + std::to_string(tensor.data.size()) +
                                  " values");
    }
    const int64_t bytes = static_cast<int64_t>(tensor.data.size() * sizeof(float));
    header[name] = {{"dtype", "F32"}, {"shape", tensor.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  if (!metadata.empty()) header[kMetadataKey] = metadata;

  std::string text;
  try {
    text = header.dump();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("safetensors: cannot encode the header for " + path.string() + ": " +
                                e.what());
  }
  // Padding keeps the data section 8-byte aligned for readers that map the file.
  text.append((8 - text.size() % 8) % 8, ' ');
  const uint64_t header_bytes = text.size();

  AtomicFileWriter writer(path);
  writer.Write(&header_bytes, sizeof(header_bytes));
  writer.Write(text.data(), text.size());
  for (const auto& [name, tensor] : tensors) {
    writer.Write(tensor.data.data(), tensor.data.size() * sizeof(float));
  }
  writer.Commit();
}

TensorMap LoadSafetensors(const std::filesystem::path& path, std::map<std::string, std::string>* metadata) {
  const std::string bytes = ReadWholeFile(path);
  if (bytes.size() < 8) {
    Refuse(path, "too short (" + std::to_string(bytes.size()) + " bytes) for the 8-byte header length");
  }
  uint64_t header_bytes;
  std::memcpy(&header_bytes, bytes.data(), sizeof(header_bytes));
  if (header_bytes > kMaxHeaderBytes || header_bytes > bytes.size() - 8) {
    Refuse(path, "bad header length " + std::to_string(header_bytes) + " (the file has " +
                     std::to_string(bytes.size()) + " bytes)");
  }
  const char* const header_begin = bytes.data() + 8;
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(header_begin, header_begin + header_bytes);
  } catch (const nlohmann::json::exception& e) {
    Refuse(path, std::string("JSON error in the header: ") + e.what());
  }
  if (!header.is_object()) Refuse(path, "the JSON header is not an object");

  const char* const data = header_begin + header_bytes;
  const int64_t data_bytes = static_cast<int64_t>(bytes.size() - 8 - header_bytes);
  TensorMap tensors;
  std::map<std::string, std::string> strings;
  std::vector<Entry> entries;
  for (const auto& [name, info] : header.items()) {
    if (name == kMetadataKey) {
      if (!info.is_object()) Refuse(path, "__metadata__ is not an object");
      for (const auto& [key, value] : info.items()) {
        if (!value.is_string()) Refuse(path, "__metadata__ value of \"" + key + "\" is not a string");
        strings[key] = value.get<std::string>();
      }
      continue;
    }
    Tensor& tensor = tensors[name];
    entries.push_back(ParseEntry(path, name, info, data_bytes, &tensor));
    const size_t tensor_bytes = static_cast<size_t>(entries.back().end - entries.back().begin);
    tensor.data.resize(tensor_bytes / sizeof(float));
    if (tensor_bytes > 0) std::memcpy(tensor.data.data(), data + entries.back().begin, tensor_bytes);
  }
  // Sorted by (begin, end), any overlap shows up between neighbours; empty tensors overlap nothing.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::pair(a.begin, a.end) < std::pair(b.begin, b.end);
  });
  int64_t covered = 0;
  const Entry* last = nullptr;
  for (const Entry& e : entries) {
    if (e.begin == e.end) continue;
    if (last != nullptr && e.begin < covered) {
      Refuse(path, "tensors \"" + last->name + "\" and \"" + e.name + "\" overlap in the data section");
    }
    covered = e.end;
    last = &e;
  }
  if (metadata != nullptr) *metadata = std::move(strings);
  return tensors;
}

}  // namespace aprl
