#include "aprl/nn/onednn_matmul.h"

#ifdef APRL_HAVE_DNNL
#include <omp.h>

#include <bit>
#include <cstdint>
#include <oneapi/dnnl/dnnl.hpp>
#include <unordered_map>
#include <vector>
#endif

#include <stdexcept>
#include <string>

namespace aprl {

#ifdef APRL_HAVE_DNNL
namespace {

using dnnl::memory;
using ConstRef = Eigen::Ref<const Eigen::MatrixXf>;

// Everything a primitive is specialised for. Operand leading dimensions are part of it: the primitive is
// built for fixed strides.
struct Shape {
  Eigen::Index m, n, k, lda, ldb;
  bool trans_a, trans_b, bias, bf16;
  bool operator==(const Shape&) const = default;
};

struct ShapeHash {
  size_t operator()(const Shape& s) const {
    size_t h = 0;
    for (Eigen::Index v : {s.m, s.n, s.k, s.lda, s.ldb}) h = h * 1000003u + static_cast<size_t>(v);
    return h * 16 + (s.trans_a ? 8 : 0) + (s.trans_b ? 4 : 0) + (s.bias ? 2 : 0) + (s.bf16 ? 1 : 0);
  }
};

// The memory objects are handles: the product points them at each call's data, and `args` shares them.
struct Product {
  dnnl::matmul matmul;
  memory src, weights, bias, dst;
  std::unordered_map<int, memory> args;
};

// One per thread: oneDNN objects are not shared between threads that run products at the same time.
struct ThreadState {
  dnnl::engine engine{dnnl::engine::kind::cpu, 0};
  dnnl::stream stream{engine};
  std::unordered_map<Shape, Product, ShapeHash> products;
  std::vector<uint16_t> a_bf16, b_bf16;
};

ThreadState& State() {
  thread_local ThreadState state;
  return state;
}

// Round to nearest even, the rounding of vcvtne2ps2bf16 (the operands here are finite).
inline uint16_t ToBf16(float x) {
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  return static_cast<uint16_t>((bits + 0x7fffu + ((bits >> 16) & 1u)) >> 16);
}

// A dense BF16 copy of `x`, column-major with leading dimension x.rows().
const uint16_t* Bf16Copy(const ConstRef& x, std::vector<uint16_t>& out) {
  out.resize(static_cast<size_t>(x.size()));
  uint16_t* to = out.data();
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const float* from = x.col(j).data();
    for (Eigen::Index i = 0; i < x.rows(); ++i) *to++ = ToBf16(from[i]);
  }
  return out.data();
}

// oneDNN is row-major, and a column-major matrix is its transpose stored row-major, so the primitive
// computes cᵀ[n×m] = op(b)ᵀ op(a)ᵀ: src = op(b)ᵀ (n×k), weights = op(a)ᵀ (k×m), dst row stride m.
Product MakeProduct(const Shape& s, const dnnl::engine& engine) {
  const memory::data_type type = s.bf16 ? memory::data_type::bf16 : memory::data_type::f32;
  const memory::dims src_strides = s.trans_b ? memory::dims{1, s.ldb} : memory::dims{s.ldb, 1};
  const memory::dims weights_strides = s.trans_a ? memory::dims{1, s.lda} : memory::dims{s.lda, 1};
  const memory::desc src({s.n, s.k}, type, src_strides), weights({s.k, s.m}, type, weights_strides);
  const memory::desc dst({s.n, s.m}, memory::data_type::f32, memory::dims{s.m, 1});
  const memory::desc bias({1, s.m}, memory::data_type::f32, memory::dims{s.m, 1});
  const auto desc =
      s.bias ? dnnl::matmul::desc(src, weights, bias, dst) : dnnl::matmul::desc(src, weights, dst);
  const dnnl::matmul::primitive_desc pd(desc, engine);
  Product p{dnnl::matmul(pd),
            memory(src, engine, nullptr),
            memory(weights, engine, nullptr),
            memory(bias, engine, nullptr),
            memory(dst, engine, nullptr),
            {}};
  p.args = {{DNNL_ARG_SRC, p.src}, {DNNL_ARG_WEIGHTS, p.weights}, {DNNL_ARG_DST, p.dst}};
  if (s.bias) p.args.emplace(DNNL_ARG_BIAS, p.bias);
  return p;
}

// oneDNN splits a primitive's work over omp_get_max_threads() when it is built and run: 1 keeps every
// product on the calling thread, inside the learners' parallel regions and outside them.
class OneThread {
 public:
  OneThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved_); }

 private:
  int saved_;
};

}  // namespace

void OneDnnMultiply(const ConstRef& a, bool trans_a, const ConstRef& b, bool trans_b, const float* bias,
                    bool bf16, Eigen::MatrixXf& c) {
  const Eigen::Index m = trans_a ? a.cols() : a.rows(), k = trans_a ? a.rows() : a.cols();
  const Eigen::Index n = trans_b ? b.rows() : b.cols();
  if ((trans_b ? b.cols() : b.rows()) != k) throw std::invalid_argument("OneDnnMultiply: inner sizes differ");
  c.resize(m, n);
  if (c.size() == 0) return;
  ThreadState& state = State();
  const void* a_data = a.data();
  const void* b_data = b.data();
  Eigen::Index lda = a.outerStride(), ldb = b.outerStride();
  if (bf16) {
    a_data = Bf16Copy(a, state.a_bf16);
    b_data = Bf16Copy(b, state.b_bf16);
    lda = a.rows();
    ldb = b.rows();
  }
  // A single column's stride is never read; a fixed one lets the vectors of every batch share a primitive.
  if (a.cols() == 1) lda = a.rows();
  if (b.cols() == 1) ldb = b.rows();
  const Shape shape{m, n, k, lda, ldb, trans_a, trans_b, bias != nullptr, bf16};
  OneThread one_thread;
  auto found = state.products.find(shape);
  if (found == state.products.end()) {
    try {
      found = state.products.emplace(shape, MakeProduct(shape, state.engine)).first;
    } catch (const dnnl::error& e) {
      throw std::runtime_error("oneDNN cannot build the " + std::to_string(m) + "x" + std::to_string(n) +
                               "x" + std::to_string(k) + (bf16 ? " BF16" : " FP32") + " product (" +
                               e.what() + "); set agent.matmul = \"eigen\"");
    }
  }
  Product& p = found->second;
  p.src.set_data_handle(const_cast<void*>(b_data));
  p.weights.set_data_handle(const_cast<void*>(a_data));
  p.dst.set_data_handle(c.data());
  if (bias) p.bias.set_data_handle(const_cast<float*>(bias));
  p.matmul.execute(state.stream, p.args);
  state.stream.wait();
}

#else

void OneDnnMultiply(const Eigen::Ref<const Eigen::MatrixXf>&, bool, const Eigen::Ref<const Eigen::MatrixXf>&,
                    bool, const float*, bool, Eigen::MatrixXf&) {
  throw std::logic_error("OneDnnMultiply: this build has no oneDNN (MatmulKernelAvailable says so first)");
}

#endif

}  // namespace aprl
