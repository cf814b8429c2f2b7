// Column-major matrix products on oneDNN's matmul primitive. A primitive is built once per shape and thread
// and kept for the thread's life; every product runs on the calling thread alone, as the learners already
// run one critic per thread, so its summation order, and so its result, never depends on the thread count.
#pragma once

#include <Eigen/Core>

namespace aprl {

// c = op(a) op(b) (+ bias, one value per row of c, when bias is not null), op transposing where asked;
// c is resized to its m × n. bf16: both operands are rounded to BF16 first, and the products accumulate in
// FP32. Only in a build with oneDNN (MatmulKernelAvailable).
void OneDnnMultiply(const Eigen::Ref<const Eigen::MatrixXf>& a, bool trans_a,
                    const Eigen::Ref<const Eigen::MatrixXf>& b, bool trans_b, const float* bias, bool bf16,
                    Eigen::MatrixXf& c);

}  // namespace aprl
