// The replay buffer of (s, a, r, mask, s') transitions: a fixed-capacity ring with uniform sampling.
// It saves to and loads from one checksummed binary file, so a resumed run samples exactly as an unbroken
// one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "aprl/agent/transition_batch.h"
#include "aprl/core/random.h"

namespace aprl {

class ReplayBuffer {
 public:
  // All storage is allocated here, once; `seed` drives the sampler's own generator Rng(seed, "replay").
  // Throws std::invalid_argument unless capacity, obs_dim and action_dim are positive.
  ReplayBuffer(int capacity, int obs_dim, int action_dim, uint64_t seed);

  // Copies one transition in; `mask` is 0 when the episode ended in a fall, else 1. When full, the oldest
  // transition is overwritten.
  void Insert(const float* observation, const float* action, float reward, float mask,
              const float* next_observation);

  // n transitions drawn uniformly with replacement from the stored ones, one per column of `batch`. Does not
  // allocate when `batch` already has the sizes for n. Throws std::logic_error when the buffer is empty.
  void Sample(int n, TransitionBatch* batch);

  // The last min(n, size()) inserted transitions, oldest first.
  void Recent(int n, TransitionBatch* batch) const;

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }
  // Every transition ever inserted, including the overwritten ones.
  int64_t total_inserted() const { return total_inserted_; }

  // Writes the whole state (contents, ring position, counters, sampler state) atomically to one file.
  // Throws std::runtime_error when the file cannot be written.
  void Save(const std::filesystem::path& path) const;

  // Reads a file written by Save. Throws aprl::InputError naming the file and the reason when it is missing,
  // truncated, of another format or version, inconsistent, or fails its checksum.
  static ReplayBuffer Load(const std::filesystem::path& path);

 private:
  // Copies stored slot `slot` into column `column` of `batch`.
  void CopyTo(int slot, int column, TransitionBatch* batch) const;

  int capacity_;
  int obs_dim_;
  int action_dim_;
  int size_ = 0;
  int write_position_ = 0;  // the slot the next Insert fills
  int64_t total_inserted_ = 0;
  Rng rng_;

  // Row-major: slot i occupies [i * dim, (i + 1) * dim), so one transition is contiguous per array.
  std::vector<float> observations_;
  std::vector<float> actions_;
  std::vector<float> rewards_;
  std::vector<float> masks_;
  std::vector<float> next_observations_;
};

}  // namespace aprl
