#include "aprl/nn/matmul_kernel.h"

#include "aprl/core/error.h"

namespace aprl {

MatmulKernel ParseMatmulKernel(const std::string& name, const std::string& key) {
  for (size_t i = 0; i < kMatmulKernelNames.size(); ++i) {
    if (name != kMatmulKernelNames[i]) continue;
    const auto kernel = static_cast<MatmulKernel>(i);
    if (kernel == MatmulKernel::kOneDnnBf16 && MatmulKernelAvailable(MatmulKernel::kOneDnn) &&
        !MatmulKernelAvailable(kernel)) {
      throw InputError(key + " = \"" + name +
                       "\" needs a processor with AVX512_BF16, which this one lacks; set " + key +
                       " = \"onednn\" (FP32)");
    }
    if (!MatmulKernelAvailable(kernel)) {
      throw InputError(key + " = \"" + name +
                       "\": this build has no oneDNN; install it (scripts/install_deps.sh installs Debian's "
                       "libdnnl-dev) and rebuild, or set " +
                       key + " = \"eigen\"");
    }
    return kernel;
  }
  throw InputError(key + " = \"" + name + "\" is not a matmul kernel; use eigen, onednn or onednn_bf16");
}

bool MatmulKernelAvailable(MatmulKernel kernel) {
#ifdef APRL_HAVE_DNNL
  return kernel != MatmulKernel::kOneDnnBf16 || __builtin_cpu_supports("avx512bf16");
#else
  return kernel == MatmulKernel::kEigen;
#endif
}

MatmulKernel Fp32Of(MatmulKernel kernel) {
  return kernel == MatmulKernel::kOneDnnBf16 ? MatmulKernel::kOneDnn : kernel;
}

}  // namespace aprl
