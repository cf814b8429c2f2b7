#include "aprl/nn/parameter_io.h"

#include "aprl/core/error.h"

namespace aprl {
namespace {

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

void FromTensor(const Tensor& t, Eigen::MatrixXf& m, const std::string& name, const std::string& origin) {
  const Tensor expected = ToTensor(m);
  if (t.shape != expected.shape) {
    throw InputError(origin + ": tensor " + name + " has shape " + ShapeText(t.shape) + ", expected " +
                     ShapeText(expected.shape) + " (the file was written with other layer sizes)");
  }
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  m = Eigen::Map<const RowMajor>(t.data.data(), m.rows(), m.cols());
}

const Tensor& Find(const TensorMap& tensors, const std::string& name, const std::string& origin) {
  const auto it = tensors.find(name);
  if (it == tensors.end()) throw InputError(origin + ": tensor " + name + " is missing");
  return it->second;
}

}  // namespace

Tensor ToTensor(const Eigen::MatrixXf& m) {
  Tensor t;
  t.shape = m.cols() == 1 ? std::vector<int64_t>{m.rows()} : std::vector<int64_t>{m.rows(), m.cols()};
  t.data.resize(m.size());
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor>(t.data.data(), m.rows(), m.cols()) = m;
  return t;
}

void AddTensors(const ParameterList& params, const std::string& prefix, TensorMap& tensors) {
  for (const Parameter* p : params) tensors[prefix + p->name] = ToTensor(p->value);
}

void AddTensors(const ParameterList& params, const std::vector<Eigen::MatrixXf>& values, const std::string& prefix,
                TensorMap& tensors) {
  for (size_t i = 0; i < params.size(); ++i) tensors[prefix + params[i]->name] = ToTensor(values[i]);
}

void ReadTensors(const TensorMap& tensors, const std::string& prefix, const ParameterList& params,
                 const std::string& origin) {
  for (Parameter* p : params) FromTensor(Find(tensors, prefix + p->name, origin), p->value, prefix + p->name, origin);
}

void ReadTensors(const TensorMap& tensors, const std::string& prefix, const ParameterList& params,
                 std::vector<Eigen::MatrixXf>& values, const std::string& origin) {
  for (size_t i = 0; i < params.size(); ++i) {
    const std::string name = prefix + params[i]->name;
    FromTensor(Find(tensors, name, origin), values[i], name, origin);
  }
}

}  // namespace aprl
