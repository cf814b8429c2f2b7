// Which library computes the network layers' matrix products (issue 18): Eigen, or oneDNN's matmul primitive
// in FP32 or with BF16 operands and FP32 accumulation. Every kernel gives the same results run after run and
// for any learner thread count; the kernels differ from each other in rounding only.
#pragma once

#include <string>
#include <vector>

namespace aprl {

enum class MatmulKernel {
  kEigen,       // Eigen's products, the reference of the tests
  kOneDnn,      // oneDNN matmul, FP32
  kOneDnnBf16,  // oneDNN matmul, operands rounded to BF16 (8 significant bits), FP32 accumulation
};

// The names agent.matmul accepts, in the order of the enum.
inline const std::vector<std::string> kMatmulKernelNames = {"eigen", "onednn", "onednn_bf16"};

// agent.matmul's default: oneDNN in FP32 where the build has it (a quarter less time per DroQ step than
// Eigen, docs/results/README.md), Eigen otherwise.
#ifdef APRL_HAVE_DNNL
inline const std::string kDefaultMatmulKernel = "onednn";
#else
inline const std::string kDefaultMatmulKernel = "eigen";
#endif

// The kernel a name means; an InputError naming `key` if the name is unknown or this build lacks oneDNN.
MatmulKernel ParseMatmulKernel(const std::string& name, const std::string& key);
// Whether this build can run `kernel` (oneDNN is optional at build time: Debian's libdnnl-dev) on this
// processor (BF16 needs AVX512_BF16).
bool MatmulKernelAvailable(MatmulKernel kernel);
// The same library in FP32: what the networks outside the critics use.
MatmulKernel Fp32Of(MatmulKernel kernel);

}  // namespace aprl
