// The p-quantile of a sample by nth_element (no interpolation): timing figures of the real-time loops.
#pragma once

#include <algorithm>
#include <vector>

namespace aprl {

// values[k] of the sorted sample with k = floor(fraction · n) (clamped); 0 for an empty sample.
inline double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(fraction * values.size()));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// The latest `capacity` values of a stream (a ring), for percentiles over a recent window.
class RecentValues {
 public:
  explicit RecentValues(size_t capacity) : capacity_(capacity) {}
  void Add(double value) {
    if (values_.size() < capacity_) {
      values_.push_back(value);
    } else {
      values_[next_] = value;
      next_ = (next_ + 1) % capacity_;
    }
  }
  const std::vector<double>& values() const { return values_; }

 private:
  size_t capacity_;
  size_t next_ = 0;
  std::vector<double> values_;
};

}  // namespace aprl
