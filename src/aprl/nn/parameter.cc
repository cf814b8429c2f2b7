#include "aprl/nn/parameter.h"

#include <cmath>
#include <stdexcept>

namespace aprl {
namespace {

void CheckMatching(const ParameterList& a, const ParameterList& b) {
  if (a.size() != b.size()) throw std::logic_error("parameter lists differ in length");
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i]->value.rows() != b[i]->value.rows() || a[i]->value.cols() != b[i]->value.cols()) {
      throw std::logic_error("parameter shapes differ: " + a[i]->name);
    }
  }
}

}  // namespace

float GlobalGradientNorm(const ParameterList& params) {
  double sum = 0;  // double: thousands of squares summed in float lose digits
  for (const Parameter* p : params) sum += p->grad.squaredNorm();
  return static_cast<float>(std::sqrt(sum));
}

void ScaleGradients(const ParameterList& params, float factor) {
  for (Parameter* p : params) p->grad *= factor;
}

float ClipGradientsByGlobalNorm(const ParameterList& params, float max_norm) {
  const float norm = GlobalGradientNorm(params);
  if (max_norm > 0 && norm > max_norm) ScaleGradients(params, max_norm / norm);
  return norm;
}

void PolyakUpdate(const ParameterList& source, const ParameterList& target, float tau) {
  CheckMatching(source, target);
  for (size_t i = 0; i < source.size(); ++i) {
    target[i]->value = tau * source[i]->value + (1.0f - tau) * target[i]->value;
  }
}

void CopyValues(const ParameterList& source, const ParameterList& target) {
  CheckMatching(source, target);
  for (size_t i = 0; i < source.size(); ++i) target[i]->value = source[i]->value;
}

}  // namespace aprl
