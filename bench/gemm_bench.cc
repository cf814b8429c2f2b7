// The DroQ critic's single-precision matrix products, timed side by side with each kernel library the build
// found (issue 18): Eigen (what aprl's nn layers use today), OpenBLAS, libxsmm, oneDNN (sgemm and matmul).
// Matrices are column-major, batch along the columns, as aprl::Linear stores them: y[out×B] = W x[in×B],
// the transpose of the row-major X·W with the same M, N, K. Names read kernel/threads:T/shape/MxNxK;
// GFLOP/s counts 2·M·N·K per product over wall-clock time, as a 2-thread product's work is not all on the
// calling thread. Run e.g. `build/bench/gemm_bench --benchmark_filter=critic1_ --benchmark_min_time=0.5`.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <Eigen/Core>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#ifdef APRL_HAVE_OPENBLAS
#include <cblas.h>
#endif
#ifdef APRL_HAVE_LIBXSMM
#include <libxsmm.h>
#endif
#ifdef APRL_HAVE_DNNL
#include <oneapi/dnnl/dnnl.h>

#include <oneapi/dnnl/dnnl.hpp>
#endif

namespace aprl {
namespace {

constexpr int kBatch = 256;             // DroQ's minibatch
constexpr int kCriticInputs = 60 + 12;  // observation + action
constexpr int kHidden = 256;            // critic_hidden = [256, 256]
constexpr double kMaxRelativeError = 1e-3;
// BF16 keeps 8 significant bits: each operand is rounded by up to 2⁻⁹ of itself, so a product of random
// operands differs from the FP32 one by about 3e-3 (relative); the FP32 accumulation adds nothing to that.
constexpr double kMaxRelativeErrorBf16 = 1e-2;

// C[m×n] = op(A) op(B), op transposing where the flag says so (A is then stored k×m, B n×k).
struct GemmShape {
  std::string name;
  int m, n, k;
  bool trans_a, trans_b;
};

// The three products of a layer in→out on a batch of columns, as aprl::Linear computes them.
void AddLayer(const std::string& layer, int inputs, int outputs, int batch, std::vector<GemmShape>* shapes) {
  shapes->push_back({layer + "_forward", outputs, batch, inputs, false, false});     // y = W x
  shapes->push_back({layer + "_weight_grad", outputs, inputs, batch, false, true});  // dW = dy xᵀ
  shapes->push_back({layer + "_input_grad", inputs, batch, outputs, true, false});   // dx = Wᵀ dy
}

std::vector<GemmShape> CriticShapes() {
  std::vector<GemmShape> shapes;
  AddLayer("critic1", kCriticInputs, kHidden, kBatch, &shapes);
  AddLayer("critic2", kHidden, kHidden, kBatch, &shapes);
  AddLayer("critic_out", kHidden, 1, kBatch, &shapes);
  // Two critics' first layers in one product, both ways it can be done: the two batches side by side through
  // one weight matrix (B = 512), or both critics' weights stacked on the shared input (512 outputs, the
  // ensemble's case).
  AddLayer("critic1_x2_batch", kCriticInputs, kHidden, 2 * kBatch, &shapes);
  AddLayer("critic1_x2_stacked", kCriticInputs, 2 * kHidden, kBatch, &shapes);
  return shapes;
}

struct Operands {
  explicit Operands(const GemmShape& s)
      : a(Eigen::MatrixXf::Random(s.trans_a ? s.k : s.m, s.trans_a ? s.m : s.k)),
        b(Eigen::MatrixXf::Random(s.trans_b ? s.n : s.k, s.trans_b ? s.k : s.n)),
        c(Eigen::MatrixXf::Zero(s.m, s.n)) {}
  Eigen::MatrixXf a, b, c;
};

template <typename Matrix>
void EigenProduct(const GemmShape& s, const Matrix& a, const Matrix& b, Matrix& c) {
  if (s.trans_a && s.trans_b) {
    c.noalias() = a.transpose() * b.transpose();
  } else if (s.trans_a) {
    c.noalias() = a.transpose() * b;
  } else if (s.trans_b) {
    c.noalias() = a * b.transpose();
  } else {
    c.noalias() = a * b;
  }
}

using Product = std::function<void()>;

// Sets up one library's product of `shape` on `ops` with `threads` threads. Returns an empty Product and says
// why in *error where the library cannot; *label names any work beyond the product that each call includes.
using ProductMaker = Product (*)(const GemmShape& shape, int threads, Operands& ops, std::string* error,
                                 std::string* label);

struct Kernel {
  std::string name;
  std::vector<int> threads;
  ProductMaker make;
  double max_relative_error = kMaxRelativeError;
};

Product MakeEigen(const GemmShape& s, int threads, Operands& ops, std::string*, std::string*) {
  Eigen::setNbThreads(threads);
  return [&s, &ops] { EigenProduct(s, ops.a, ops.b, ops.c); };
}

#ifdef APRL_HAVE_OPENBLAS
Product MakeOpenBlas(const GemmShape& s, int threads, Operands& ops, std::string*, std::string*) {
  openblas_set_num_threads(threads);
  return [&s, &ops] {
    cblas_sgemm(CblasColMajor, s.trans_a ? CblasTrans : CblasNoTrans, s.trans_b ? CblasTrans : CblasNoTrans,
                s.m, s.n, s.k, 1.0f, ops.a.data(), static_cast<int>(ops.a.rows()), ops.b.data(),
                static_cast<int>(ops.b.rows()), 0.0f, ops.c.data(), static_cast<int>(ops.c.rows()));
  };
}
#endif

#ifdef APRL_HAVE_LIBXSMM
libxsmm_smmfunction DispatchXsmm(const GemmShape& s, libxsmm_blasint lda, libxsmm_blasint ldb, int flags) {
  const libxsmm_blasint ldc = s.m;
  const float alpha = 1.0f, beta = 0.0f;
  return libxsmm_smmdispatch(s.m, s.n, s.k, &lda, &ldb, &ldc, &alpha, &beta, &flags, nullptr);
}

// libxsmm 1.17's JIT does not generate every transposed form; where it refuses one, each call transposes that
// operand into a scratch matrix first (libxsmm_otrans), as code built on libxsmm would have to.
Product MakeXsmm(const GemmShape& s, int /*threads*/, Operands& ops, std::string* error, std::string* label) {
  const int flags = (s.trans_a ? LIBXSMM_GEMM_FLAG_TRANS_A : 0) | (s.trans_b ? LIBXSMM_GEMM_FLAG_TRANS_B : 0);
  if (libxsmm_smmfunction kernel = DispatchXsmm(s, ops.a.rows(), ops.b.rows(), flags)) {
    return [kernel, &ops] { kernel(ops.a.data(), ops.b.data(), ops.c.data()); };
  }
  libxsmm_smmfunction kernel = DispatchXsmm(s, s.m, s.k, LIBXSMM_GEMM_FLAG_NONE);
  if (kernel == nullptr) {
    *error = "libxsmm_smmdispatch returned no kernel";
    return {};
  }
  *label = std::string("+otrans of") + (s.trans_a ? " A" : "") + (s.trans_b ? " B" : "");
  auto scratch = std::make_shared<Operands>(GemmShape{s.name, s.m, s.n, s.k, false, false});
  return [kernel, &s, &ops, scratch] {
    // otrans reads an m×n column-major matrix (leading dimension ldi) and writes its n×m transpose.
    if (s.trans_a) libxsmm_otrans(scratch->a.data(), ops.a.data(), sizeof(float), s.k, s.m, s.k, s.m);
    if (s.trans_b) libxsmm_otrans(scratch->b.data(), ops.b.data(), sizeof(float), s.n, s.k, s.n, s.k);
    kernel(s.trans_a ? scratch->a.data() : ops.a.data(), s.trans_b ? scratch->b.data() : ops.b.data(),
           ops.c.data());
  };
}
#endif

#ifdef APRL_HAVE_DNNL
// dnnl_sgemm is row-major: it computes the column-major C = op(A) op(B) as the row-major Cᵀ = op(B)ᵀ op(A)ᵀ.
Product MakeDnnlSgemm(const GemmShape& s, int threads, Operands& ops, std::string*, std::string*) {
  omp_set_num_threads(threads);  // Debian's oneDNN runs on OpenMP and reads the thread count per call
  return [&s, &ops] {
    dnnl_sgemm(s.trans_b ? 'T' : 'N', s.trans_a ? 'T' : 'N', s.n, s.m, s.k, 1.0f, ops.b.data(), ops.b.rows(),
               ops.a.data(), ops.a.rows(), 0.0f, ops.c.data(), ops.c.rows());
  };
}

// An operand of the product over FP32 `data` with the given dims and strides: the data itself, or with bf16
// a BF16 copy of it in the same layout, converted here, once.
dnnl::memory Operand(float* data, const dnnl::memory::dims& dims, const dnnl::memory::dims& strides,
                     bool bf16, const dnnl::engine& engine, dnnl::stream& stream) {
  using dnnl::memory;
  memory f32({dims, memory::data_type::f32, strides}, engine, data);
  if (!bf16) return f32;
  memory converted({dims, memory::data_type::bf16, strides}, engine);
  dnnl::reorder(f32, converted).execute(stream, f32, converted);
  stream.wait();
  return converted;
}

// The matmul primitive is built once per shape, as a layer would keep it. Its fast paths want a row-major
// destination, so it computes the row-major Cᵀ = op(B)ᵀ op(A)ᵀ, reading the operands through strides.
// The label names the implementation oneDNN chose ("ref" is its slow reference code). With bf16 the two
// operands are converted to BF16 once, outside the timed product (as a layer would keep its weights in BF16
// and write its activations in BF16 from the previous product's epilogue), and C accumulates in FP32.
Product MakeDnnlMatmulOf(const GemmShape& s, int threads, Operands& ops, bool bf16, std::string* error,
                         std::string* label) {
  using dnnl::memory;
  omp_set_num_threads(threads);  // the primitive splits its work for the thread count it is created with
  struct State {
    dnnl::engine engine{dnnl::engine::kind::cpu, 0};
    dnnl::stream stream{engine};
    dnnl::matmul matmul;
    std::unordered_map<int, memory> args;
  };
  try {
    auto state = std::make_shared<State>();
    const memory::dim lda = ops.a.rows(), ldb = ops.b.rows(), ldc = ops.c.rows();
    const memory::data_type type = bf16 ? memory::data_type::bf16 : memory::data_type::f32;
    const memory::dims src_strides = s.trans_b ? memory::dims{1, ldb} : memory::dims{ldb, 1};
    const memory::dims weights_strides = s.trans_a ? memory::dims{1, lda} : memory::dims{lda, 1};
    const memory::desc src_md({s.n, s.k}, type, src_strides), weights_md({s.k, s.m}, type, weights_strides);
    const memory::desc dst_md({s.n, s.m}, memory::data_type::f32, memory::dims{ldc, 1});
    const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(src_md, weights_md, dst_md), state->engine);
    *label = pd.impl_info_str();
    state->matmul = dnnl::matmul(pd);
    state->args = {
        {DNNL_ARG_SRC, Operand(ops.b.data(), {s.n, s.k}, src_strides, bf16, state->engine, state->stream)},
        {DNNL_ARG_WEIGHTS,
         Operand(ops.a.data(), {s.k, s.m}, weights_strides, bf16, state->engine, state->stream)},
        {DNNL_ARG_DST, memory(dst_md, state->engine, ops.c.data())}};
    return [state] {
      state->matmul.execute(state->stream, state->args);
      state->stream.wait();
    };
  } catch (const dnnl::error& e) {
    *error = std::string("oneDNN matmul: ") + e.what();
    return {};
  }
}

Product MakeDnnlMatmul(const GemmShape& s, int threads, Operands& ops, std::string* error,
                       std::string* label) {
  return MakeDnnlMatmulOf(s, threads, ops, false, error, label);
}

Product MakeDnnlMatmulBf16(const GemmShape& s, int threads, Operands& ops, std::string* error,
                           std::string* label) {
  return MakeDnnlMatmulOf(s, threads, ops, true, error, label);
}
#endif

std::vector<Kernel> AvailableKernels() {
  std::vector<Kernel> kernels = {{"eigen", {1, 2}, MakeEigen}};
#ifdef APRL_HAVE_OPENBLAS
  kernels.push_back({"openblas", {1, 2}, MakeOpenBlas});
#endif
#ifdef APRL_HAVE_LIBXSMM
  kernels.push_back({"libxsmm", {1}, MakeXsmm});  // a libxsmm kernel runs on the calling thread only
#endif
#ifdef APRL_HAVE_DNNL
  kernels.push_back({"onednn_sgemm", {1, 2}, MakeDnnlSgemm});
  kernels.push_back({"onednn_matmul", {1, 2}, MakeDnnlMatmul});
  kernels.push_back({"onednn_matmul_bf16", {1, 2}, MakeDnnlMatmulBf16, kMaxRelativeErrorBf16});
#endif
  return kernels;
}

// ‖C − C_ref‖ / ‖C_ref‖ (Frobenius) against Eigen's double-precision product of the same float operands.
double RelativeError(const GemmShape& s, const Operands& ops) {
  const Eigen::MatrixXd a = ops.a.cast<double>(), b = ops.b.cast<double>();
  Eigen::MatrixXd reference(s.m, s.n);
  EigenProduct(s, a, b, reference);
  return (ops.c.cast<double>() - reference).norm() / reference.norm();
}

void RunGemm(benchmark::State& state, const Kernel& kernel, const GemmShape& shape, int threads) {
  Operands ops(shape);
  std::string error, label;
  const Product product = kernel.make(shape, threads, ops, &error, &label);
  if (!product) {
    std::cerr << kernel.name << " " << shape.name << ": " << error << "\n";
    state.SkipWithError(error.c_str());
    return;
  }
  product();
  const double relative_error = RelativeError(shape, ops);
  if (!(relative_error <= kernel.max_relative_error)) {
    error = "product differs from Eigen's by " + std::to_string(relative_error) + " (relative)";
    std::cerr << kernel.name << " " << shape.name << ": " << error << "\n";
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state) {
    product();
    benchmark::DoNotOptimize(ops.c.data());
    benchmark::ClobberMemory();
  }
  const double flops = 2.0 * shape.m * shape.n * shape.k;
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops * 1e-9 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rel_err"] = relative_error;
  state.SetLabel(label);
}

void RegisterAll() {
  static const std::vector<GemmShape> shapes = CriticShapes();
  static const std::vector<Kernel> kernels = AvailableKernels();
  for (const GemmShape& shape : shapes) {
    for (const Kernel& kernel : kernels) {
      for (const int threads : kernel.threads) {
        const std::string name = kernel.name + "/threads:" + std::to_string(threads) + "/" + shape.name +
                                 "/" + std::to_string(shape.m) + "x" + std::to_string(shape.n) + "x" +
                                 std::to_string(shape.k);
        benchmark::RegisterBenchmark(
            name.c_str(),
            [&kernel, &shape, threads](benchmark::State& state) { RunGemm(state, kernel, shape, threads); })
            ->UseRealTime()
            ->Unit(benchmark::kMicrosecond);
      }
    }
  }
}

}  // namespace
}  // namespace aprl

int main(int argc, char** argv) {
#ifdef APRL_HAVE_LIBXSMM
  libxsmm_init();
#endif
  aprl::RegisterAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
#ifdef APRL_HAVE_LIBXSMM
  libxsmm_finalize();
#endif
  return 0;
}
