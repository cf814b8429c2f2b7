#include "aprl/agent/replay_buffer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

#include "aprl/core/atomic_file.h"
#include "aprl/core/checksum.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

// The file stores floats and integers as the host holds them; that is only the declared little-endian format
// on little-endian hosts.
static_assert(std::endian::native == std::endian::little, "the replay buffer file format is little-endian");

// File layout, all little-endian (see Save):
//   0  char[8]  magic "APRLRB\0\0"
//   8  u32      format version
//  12  u32      obs_dim, 16 u32 action_dim, 20 u32 capacity
//  24  u64      size, 32 u64 write position, 40 u64 total inserted
//  48  u64[4]   sampler Rng state
//  80  f32      observations[size][obs_dim], actions[size][action_dim], rewards[size], masks[size],
//               next_observations[size][obs_dim]   (slots 0 .. size-1 in storage order)
//  end u32      CRC-32C of every byte before it
constexpr std::array<char, 8> kMagic = {'A', 'P', 'R', 'L', 'R', 'B', '\0', '\0'};
constexpr uint32_t kFormatVersion = 1;
constexpr size_t kHeaderBytes = 80;
constexpr size_t kChecksumBytes = 4;

struct Header {
  uint32_t version = kFormatVersion;
  uint32_t obs_dim = 0;
  uint32_t action_dim = 0;
  uint32_t capacity = 0;
  uint64_t size = 0;
  uint64_t write_position = 0;
  uint64_t total_inserted = 0;
  Rng::State rng_state{};
};

template <typename T>
void Store(std::array<std::byte, kHeaderBytes>& bytes, size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

template <typename T>
T Fetch(const std::array<std::byte, kHeaderBytes>& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

std::array<std::byte, kHeaderBytes> EncodeHeader(const Header& h) {
  std::array<std::byte, kHeaderBytes> bytes{};
  std::memcpy(bytes.data(), kMagic.data(), kMagic.size());
  Store(bytes, 8, h.version);
  Store(bytes, 12, h.obs_dim);
  Store(bytes, 16, h.action_dim);
  Store(bytes, 20, h.capacity);
  Store(bytes, 24, h.size);
  Store(bytes, 32, h.write_position);
  Store(bytes, 40, h.total_inserted);
  for (int i = 0; i < 4; ++i) Store(bytes, 48 + 8 * i, h.rng_state[i]);
  return bytes;
}

Header DecodeHeader(const std::array<std::byte, kHeaderBytes>& bytes) {
  Header h;
  h.version = Fetch<uint32_t>(bytes, 8);
  h.obs_dim = Fetch<uint32_t>(bytes, 12);
  h.action_dim = Fetch<uint32_t>(bytes, 16);
  h.capacity = Fetch<uint32_t>(bytes, 20);
  h.size = Fetch<uint64_t>(bytes, 24);
  h.write_position = Fetch<uint64_t>(bytes, 32);
  h.total_inserted = Fetch<uint64_t>(bytes, 40);
  for (int i = 0; i < 4; ++i) h.rng_state[i] = Fetch<uint64_t>(bytes, 48 + 8 * i);
  return h;
}

// 128-bit so that no corrupted size can overflow the comparison with the real file length.
unsigned __int128 ExpectedFileBytes(const Header& h) {
  const unsigned __int128 floats_per_row = 2 * static_cast<unsigned __int128>(h.obs_dim) + h.action_dim + 2;
  return kHeaderBytes + static_cast<unsigned __int128>(h.size) * floats_per_row * sizeof(float) +
         kChecksumBytes;
}

std::string Hex(uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08X", value);
  return text;
}

[[noreturn]] void Refuse(const std::filesystem::path& path, const std::string& reason) {
  throw InputError("cannot load replay buffer " + path.string() + ": " + reason);
}

// Reads exactly n bytes or refuses the file.
void ReadExactly(std::ifstream& in, const std::filesystem::path& path, void* out, size_t n) {
  in.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
  if (static_cast<size_t>(in.gcount()) != n) Refuse(path, "read failed");
}

// The stored CRC is checked in a first pass, before anything is allocated from header fields it protects.
void VerifyChecksum(std::ifstream& in, const std::filesystem::path& path, uint64_t file_bytes) {
  in.seekg(0);
  std::vector<char> chunk(1 << 20);
  uint32_t computed = 0;
  for (uint64_t left = file_bytes - kChecksumBytes; left > 0;) {
    const size_t n = static_cast<size_t>(std::min<uint64_t>(left, chunk.size()));
    ReadExactly(in, path, chunk.data(), n);
    computed = crc32c::Update(computed, chunk.data(), n);
    left -= n;
  }
  uint32_t stored;
  ReadExactly(in, path, &stored, sizeof(stored));
  if (stored != computed) {
    Refuse(path, "checksum mismatch (stored " + Hex(stored) + ", computed " + Hex(computed) +
                     "): the file is corrupted");
  }
}

// Fields a valid writer can produce; anything else is refused even with a matching checksum.
void ValidateHeader(const Header& h, const std::filesystem::path& path) {
  constexpr uint64_t kMaxInt = std::numeric_limits<int>::max();
  if (h.obs_dim == 0 || h.action_dim == 0 || h.capacity == 0 || h.obs_dim > kMaxInt ||
      h.action_dim > kMaxInt || h.capacity > kMaxInt) {
    Refuse(path, "inconsistent header: obs_dim " + std::to_string(h.obs_dim) + ", action_dim " +
                     std::to_string(h.action_dim) + ", capacity " + std::to_string(h.capacity));
  }
  const bool full = h.size == h.capacity;
  if (h.size > h.capacity || h.total_inserted > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()) ||
      h.write_position >= h.capacity || h.total_inserted < h.size ||
      (!full && (h.write_position != h.size || h.total_inserted != h.size)) ||
      h.total_inserted % h.capacity != h.write_position) {
    Refuse(path, "inconsistent header: size " + std::to_string(h.size) + ", capacity " +
                     std::to_string(h.capacity) + ", write position " + std::to_string(h.write_position) +
                     ", total inserted " + std::to_string(h.total_inserted));
  }
}

}  // namespace

ReplayBuffer::ReplayBuffer(int capacity, int obs_dim, int action_dim, uint64_t seed)
    : capacity_(capacity), obs_dim_(obs_dim), action_dim_(action_dim), rng_(seed, "replay") {
  if (capacity <= 0 || obs_dim <= 0 || action_dim <= 0) {
    throw std::invalid_argument("ReplayBuffer needs positive capacity, obs_dim and action_dim, got " +
                                std::to_string(capacity) + ", " + std::to_string(obs_dim) + ", " +
                                std::to_string(action_dim));
  }
  const size_t rows = static_cast<size_t>(capacity);
  observations_.resize(rows * obs_dim);
  actions_.resize(rows * action_dim);
  rewards_.resize(rows);
  masks_.resize(rows);
  next_observations_.resize(rows * obs_dim);
}

void ReplayBuffer::Insert(const float* observation, const float* action, float reward, float mask,
                          const float* next_observation) {
  const size_t slot = static_cast<size_t>(write_position_);
  std::copy_n(observation, obs_dim_, observations_.data() + slot * obs_dim_);
  std::copy_n(action, action_dim_, actions_.data() + slot * action_dim_);
  rewards_[slot] = reward;
  masks_[slot] = mask;
  std::copy_n(next_observation, obs_dim_, next_observations_.data() + slot * obs_dim_);
  write_position_ = (write_position_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++total_inserted_;
}

void ReplayBuffer::CopyTo(int slot, int column, TransitionBatch* batch) const {
  const size_t s = static_cast<size_t>(slot);
  std::copy_n(observations_.data() + s * obs_dim_, obs_dim_, batch->observation.col(column).data());
  std::copy_n(actions_.data() + s * action_dim_, action_dim_, batch->action.col(column).data());
  batch->reward[column] = rewards_[s];
  batch->mask[column] = masks_[s];
  std::copy_n(next_observations_.data() + s * obs_dim_, obs_dim_, batch->next_observation.col(column).data());
}

void ReplayBuffer::Sample(int n, TransitionBatch* batch) {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::Sample on an empty buffer");
  if (n < 0) throw std::invalid_argument("ReplayBuffer::Sample with negative n " + std::to_string(n));
  batch->Resize(obs_dim_, action_dim_, n);
  for (int j = 0; j < n; ++j) CopyTo(static_cast<int>(rng_.Below(static_cast<uint64_t>(size_))), j, batch);
}

void ReplayBuffer::Recent(int n, TransitionBatch* batch) const {
  const int m = std::clamp(n, 0, size_);
  batch->Resize(obs_dim_, action_dim_, m);
  // The newest transition sits just before write_position_, with wrap-around once the ring has turned.
  const int first = (write_position_ - m + capacity_) % capacity_;
  for (int j = 0; j < m; ++j) CopyTo((first + j) % capacity_, j, batch);
}

void ReplayBuffer::Save(const std::filesystem::path& path) const {
  Header h;
  h.obs_dim = static_cast<uint32_t>(obs_dim_);
  h.action_dim = static_cast<uint32_t>(action_dim_);
  h.capacity = static_cast<uint32_t>(capacity_);
  h.size = static_cast<uint64_t>(size_);
  h.write_position = static_cast<uint64_t>(write_position_);
  h.total_inserted = static_cast<uint64_t>(total_inserted_);
  h.rng_state = rng_.state();
  const std::array<std::byte, kHeaderBytes> header = EncodeHeader(h);

  AtomicFileWriter writer(path);
  uint32_t crc = 0;
  const auto write = [&](const void* data, size_t n) {
    writer.Write(data, n);
    crc = crc32c::Update(crc, data, n);
  };
  const size_t rows = static_cast<size_t>(size_);
  write(header.data(), header.size());
  write(observations_.data(), rows * obs_dim_ * sizeof(float));
  write(actions_.data(), rows * action_dim_ * sizeof(float));
  write(rewards_.data(), rows * sizeof(float));
  write(masks_.data(), rows * sizeof(float));
  write(next_observations_.data(), rows * obs_dim_ * sizeof(float));
  writer.Write(&crc, sizeof(crc));
  writer.Commit();
}

ReplayBuffer ReplayBuffer::Load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Refuse(path, std::generic_category().message(errno));
  in.seekg(0, std::ios::end);
  const uint64_t file_bytes = static_cast<uint64_t>(in.tellg());
  in.seekg(0);

  std::array<std::byte, kHeaderBytes> header_bytes{};
  const size_t head = static_cast<size_t>(std::min<uint64_t>(file_bytes, kHeaderBytes));
  ReadExactly(in, path, header_bytes.data(), head);
  const std::string found = ", the file has " + std::to_string(file_bytes) + " bytes";
  if (file_bytes < kMagic.size()) Refuse(path, "truncated (shorter than the header" + found + ")");
  if (std::memcmp(header_bytes.data(), kMagic.data(), kMagic.size()) != 0) {
    Refuse(path, "not a replay buffer file (wrong magic, expected \"APRLRB\")");
  }
  if (file_bytes < 12) Refuse(path, "truncated (shorter than the header" + found + ")");
  const Header h = DecodeHeader(header_bytes);
  if (h.version != kFormatVersion) {
    Refuse(path, "unsupported format version " + std::to_string(h.version) + " (this build reads version " +
                     std::to_string(kFormatVersion) + ")");
  }
  if (file_bytes < kHeaderBytes + kChecksumBytes) {
    Refuse(path, "truncated (shorter than the header" + found + ")");
  }
  const unsigned __int128 expected = ExpectedFileBytes(h);
  if (file_bytes != expected) {
    const std::string implied = expected > std::numeric_limits<uint64_t>::max()
                                    ? "more than 2^64"
                                    : std::to_string(uint64_t(expected));
    if (file_bytes < expected)
      Refuse(path, "truncated (the header implies " + implied + " bytes" + found + ")");
    Refuse(path, "length mismatch (the header implies " + implied + " bytes" + found +
                     "): trailing data or a corrupted header");
  }
  VerifyChecksum(in, path, file_bytes);
  ValidateHeader(h, path);

  ReplayBuffer buffer(static_cast<int>(h.capacity), static_cast<int>(h.obs_dim),
                      static_cast<int>(h.action_dim), 0);
  buffer.size_ = static_cast<int>(h.size);
  buffer.write_position_ = static_cast<int>(h.write_position);
  buffer.total_inserted_ = static_cast<int64_t>(h.total_inserted);
  buffer.rng_.set_state(h.rng_state);
  const size_t rows = static_cast<size_t>(h.size);
  in.seekg(kHeaderBytes);
  ReadExactly(in, path, buffer.observations_.data(), rows * h.obs_dim * sizeof(float));
  ReadExactly(in, path, buffer.actions_.data(), rows * h.action_dim * sizeof(float));
  ReadExactly(in, path, buffer.rewards_.data(), rows * sizeof(float));
  ReadExactly(in, path, buffer.masks_.data(), rows * sizeof(float));
  ReadExactly(in, path, buffer.next_observations_.data(), rows * h.obs_dim * sizeof(float));
  return buffer;
}

}  // namespace aprl
