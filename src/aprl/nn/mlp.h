// A feed-forward network: hidden blocks Linear → [Dropout] → [LayerNorm] → ReLU, then a final Linear.
// Parameters live in Mlp; activations of one batch live in an MlpWorkspace (one per batch size in use).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "aprl/core/random.h"
#include "aprl/nn/dropout.h"
#include "aprl/nn/layer_norm.h"
#include "aprl/nn/linear.h"

namespace aprl {

struct MlpSpec {
  int inputs = 0;
  std::vector<int> hidden;  // widths of the hidden blocks
  int outputs = 0;
  float dropout = 0.0f;     // rate in every hidden block; 0 = no dropout layer
  bool layer_norm = false;  // LayerNorm in every hidden block
};

// Everything one forward/backward pass of one batch needs; allocated on first use, reused after.
struct MlpWorkspace {
  std::vector<Eigen::MatrixXf> hidden;      // output of each hidden block (after ReLU)
  std::vector<DropoutMask> mask;            // dropout masks
  std::vector<Eigen::MatrixXf> x_hat;       // LayerNorm normalised inputs
  std::vector<Eigen::RowVectorXf> inv_std;  // LayerNorm 1/σ per column
  Eigen::MatrixXf output;                   // network output
  Eigen::MatrixXf grad, grad_next;          // backward scratch
  Eigen::MatrixXf input_grad;               // d loss / d input rows, when asked for
};

class Mlp {
 public:
  // `name` prefixes every parameter name ("critic0.1.weight").
  Mlp(const MlpSpec& spec, const std::string& name);

  // ws.output = f(x). dropout_rng must be given when the network has dropout.
  void Forward(const ConstMatrixRef& x, MlpWorkspace& ws, Rng* dropout_rng) const;
  // Backward from d_output (d loss / d output) through the last Forward on `x` with `ws`.
  // parameter_gradients: set every parameter's grad. input_rows > 0: ws.input_grad = d loss / d x for
  // rows [input_first, input_first + input_rows).
  void Backward(const ConstMatrixRef& x, const Eigen::MatrixXf& d_output, MlpWorkspace& ws,
                bool parameter_gradients, int input_first = 0, int input_rows = 0);

  // Orthogonal weights with `gain` (output layer gain too), zero biases, unit LayerNorm scales.
  void InitOrthogonal(float gain, Rng& rng);
  // Xavier-uniform weights, zero biases, unit LayerNorm scales.
  void InitXavierUniform(Rng& rng);

  // All parameters in a fixed order (the order of checkpoints and of Polyak averaging).
  const ParameterList& parameters() const { return parameters_; }
  const MlpSpec& spec() const { return spec_; }
  int64_t parameter_count() const;

 private:
  void ResetNormalization();

  MlpSpec spec_;
  std::vector<Linear> linears_;  // hidden.size() + 1
  std::vector<LayerNorm> norms_;
  std::unique_ptr<Dropout> dropout_;
  ParameterList parameters_;
};

}  // namespace aprl
