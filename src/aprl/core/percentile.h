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

}  // namespace aprl
