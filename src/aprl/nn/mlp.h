// A feed-forward network: hidden blocks Linear → [Dropout] → [LayerNorm] → ReLU [→ BatchRenorm], then a
// final Linear, with batch renormalisation also on the input when it is on (CrossQ). Parameters and
// normalisation statistics live in Mlp; activations of one batch live in an MlpWorkspace.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "aprl/core/random.h"
#include "aprl/nn/batch_renorm.h"
#include "aprl/nn/dropout.h"
#include "aprl/nn/layer_norm.h"
#include "aprl/nn/linear.h"

namespace aprl {

struct MlpSpec {
  int inputs = 0;
  std::vector<int> hidden;  // widths of the hidden blocks
  int outputs = 0;
  float dropout = 0.0f;       // rate in every hidden block; 0 = no dropout layer
  bool layer_norm = false;    // LayerNorm in every hidden block
  bool batch_renorm = false;  // BatchRenorm on the input and after every hidden ReLU
  BatchRenormSettings renorm{};
  MatmulKernel matmul = MatmulKernel::kEigen;  // of every Linear
};

// Which statistics a forward pass normalises with (networks with batch renormalisation only).
enum class NormMode {
  kEval,      // the running statistics: acting, targets, a frozen critic
  kTraining,  // the batch's: a pass whose gradient is taken and whose statistics update the running ones
};

// Everything one forward/backward pass of one batch needs; allocated on first use, reused after.
struct MlpWorkspace {
  std::vector<Eigen::MatrixXf> hidden;      // output of each hidden block (after ReLU)
  std::vector<DropoutMask> mask;            // dropout masks
  std::vector<Eigen::MatrixXf> x_hat;       // LayerNorm normalised inputs
  std::vector<Eigen::RowVectorXf> inv_std;  // LayerNorm 1/σ per column
  std::vector<Eigen::MatrixXf> activated;   // ReLU output of each hidden block, before its BatchRenorm
  std::vector<BatchRenormCache> renorm;     // input's and each block's batch statistics (kTraining)
  Eigen::MatrixXf normalized_input;         // the input after its BatchRenorm
  Eigen::MatrixXf renorm_input_grad;        // d loss / d input, every row, through the input's BatchRenorm
  NormMode mode = NormMode::kEval;          // of the last Forward
  Eigen::MatrixXf output;                   // network output
  Eigen::MatrixXf grad, grad_next;          // backward scratch
  Eigen::MatrixXf input_grad;               // d loss / d input rows, when asked for
};

class Mlp {
 public:
  // `name` prefixes every parameter name ("critic0.1.weight").
  Mlp(const MlpSpec& spec, const std::string& name);

  // ws.output = f(x). dropout_rng must be given when the network has dropout; `mode` matters only with
  // batch renormalisation.
  void Forward(const ConstMatrixRef& x, MlpWorkspace& ws, Rng* dropout_rng,
               NormMode mode = NormMode::kEval) const;
  // Backward from d_output (d loss / d output) through the last Forward on `x` with `ws` (either mode).
  // parameter_gradients: set every parameter's grad. input_rows > 0: ws.input_grad = d loss / d x for
  // rows [input_first, input_first + input_rows).
  void Backward(const ConstMatrixRef& x, const Eigen::MatrixXf& d_output, MlpWorkspace& ws,
                bool parameter_gradients, int input_first = 0, int input_rows = 0);
  // Moves the running statistics towards those of the last kTraining Forward with `ws`.
  void UpdateStatistics(const MlpWorkspace& ws);

  // Orthogonal weights with `gain` (output layer gain too), zero biases, unit LayerNorm scales.
  void InitOrthogonal(float gain, Rng& rng);
  // Xavier-uniform weights, zero biases, unit LayerNorm scales.
  void InitXavierUniform(Rng& rng);

  // All parameters in a fixed order (the order of checkpoints and of Polyak averaging).
  const ParameterList& parameters() const { return parameters_; }
  // The running statistics of the batch renormalisation layers (state, not trained; empty without them).
  const ParameterList& statistics() const { return statistics_; }
  // The batch renormalisation layers: the input's first, then one per hidden block.
  std::vector<BatchRenorm>& renorms() { return renorms_; }
  const MlpSpec& spec() const { return spec_; }
  int64_t parameter_count() const;

 private:
  void ResetNormalization();
  // BatchRenorm k (0: the input's) forward in ws.mode, and its backward in place on d.
  void Renormalize(size_t k, const ConstMatrixRef& x, MlpWorkspace& ws, Eigen::MatrixXf& y) const;
  void RenormalizeBackward(size_t k, MlpWorkspace& ws, Eigen::MatrixXf& d, bool parameter_gradients);

  MlpSpec spec_;
  std::vector<Linear> linears_;  // hidden.size() + 1
  std::vector<LayerNorm> norms_;
  std::vector<BatchRenorm> renorms_;
  std::unique_ptr<Dropout> dropout_;
  ParameterList parameters_;
  ParameterList statistics_;
};

}  // namespace aprl
