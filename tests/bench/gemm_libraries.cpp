// The GEMMs of one anchor update (tests/bench/compare_update.py's shapes, batch 128) timed with Eigen
// as core/ calls it and with the small-GEMM libraries Debian ships, one thread, interleaved rounds.
// Not part of the build (it needs three libraries nothing else uses); docs/performance.md, "A
// small-matrix GEMM library?", has what it measured. To run it:
//
//   apt-get install libxsmm-dev libopenblas-dev libblis-dev
//   mkdir -p /tmp/xs/inc && cp /usr/include/libxsmm_source.h /tmp/xs/inc/ && ln -sfn /usr/include/libxsmm /tmp/xs/src
//   g++ -O2 -march=x86-64-v4 -DNDEBUG -DEIGEN_DONT_PARALLELIZE -ffp-contract=off -I/tmp/xs/inc \
//       -I/usr/include/eigen3 -I/usr/include/libxsmm tests/bench/gemm_libraries.cpp -o /tmp/gemm_libraries -ldl -lblas
//   OPENBLAS_NUM_THREADS=1 BLIS_NUM_THREADS=1 OMP_NUM_THREADS=1 /tmp/gemm_libraries 64 3000   # hidden, rounds' updates
//
// (Debian's libxsmm is header-only: libxsmm_source.h includes ../src/*.c, hence the /tmp/xs tree.
// OpenBLAS and BLIS both export cblas_sgemm, so each is opened on its own with dlopen.)
#include <Eigen/Dense>
#include <cblas.h>
#include <libxsmm_source.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <string>
#include <vector>
using M = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Cm = Eigen::MatrixXf;
struct Shape { int m, n, k; };  // C (m x n) = A (m x k) B (k x n)
typedef void (*sgemm_t)(CBLAS_LAYOUT, CBLAS_TRANSPOSE, CBLAS_TRANSPOSE, int, int, int, float, const float*, int,
                        const float*, int, float, float*, int);
int main(int argc, char** argv) {
  int H = argc > 1 ? std::atoi(argv[1]) : 64, B = 128, reps = argc > 2 ? std::atoi(argv[2]) : 2000;
  Eigen::setCpuCacheSizes(32 * 1024, 1024 * 1024, 32 * 1024 * 1024);
  // Layers as in -> out: actor sub-networks and global network, critic.
  std::vector<std::pair<int, int>> actor = {{12, 32}, {32, 16}, {16, 3}, {4, 32}, {32, 16}, {16, 3}, {25, H}, {H, H}, {H, 3}};
  std::vector<std::pair<int, int>> critic = {{22, H}, {H, H}, {H, 1}};
  std::vector<Shape> s;
  auto fwd = [&](auto& L) { for (auto [i, o] : L) s.push_back({B, o, i}); };
  auto bwd = [&](auto& L, bool dw) { for (auto [i, o] : L) { s.push_back({B, i, o}); if (dw) s.push_back({o, i, B}); } };
  fwd(actor); fwd(critic);              // TD target (target networks)
  fwd(critic); bwd(critic, true);       // critic step
  fwd(actor); fwd(critic); bwd(critic, false); bwd(actor, true);  // actor step (critic frozen)
  void* ob = dlopen("/usr/lib/x86_64-linux-gnu/openblas-pthread/libopenblas.so.0", RTLD_NOW | RTLD_LOCAL);
  void* bl = dlopen("/usr/lib/x86_64-linux-gnu/blis-openmp/libblis.so.4", RTLD_NOW | RTLD_LOCAL);
  if (!bl) bl = dlopen("libblis.so.4", RTLD_NOW | RTLD_LOCAL);
  sgemm_t ob_gemm = ob ? (sgemm_t)dlsym(ob, "cblas_sgemm") : nullptr;
  sgemm_t bl_gemm = bl ? (sgemm_t)dlsym(bl, "cblas_sgemm") : nullptr;
  std::printf("openblas %s blis %s\n", ob_gemm ? "yes" : dlerror(), bl_gemm ? "yes" : "no");
  libxsmm_init();
  double flops = 0;
  for (auto& x : s) flops += 2.0 * x.m * x.n * x.k;
  std::vector<M> A, Bm, C; std::vector<Cm> Ac, Bc, Cc; std::vector<libxsmm_smmfunction> kx;
  for (auto& x : s) {
    A.push_back(M::Random(x.m, x.k)); Bm.push_back(M::Random(x.k, x.n)); C.push_back(M::Zero(x.m, x.n));
    Ac.push_back(Cm::Random(x.m, x.k)); Bc.push_back(Cm::Random(x.k, x.n)); Cc.push_back(Cm::Zero(x.m, x.n));
    float alpha = 1, beta = 0; int flags = LIBXSMM_GEMM_FLAGS('N', 'N');
    kx.push_back(libxsmm_smmdispatch(x.m, x.n, x.k, nullptr, nullptr, nullptr, &alpha, &beta, &flags, nullptr));
  }
  auto time = [&](const char* name, auto body) {
    for (int w = 0; w < 50; ++w) body();
    auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r) body();
    double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps;
    std::printf("%-28s %8.2f us per update's GEMMs  %6.1f GFLOP/s\n", name, us, flops / us * 1e-3);
  };
  std::printf("H=%d: %zu GEMMs, %.2f MFLOP per update\n", H, s.size(), flops * 1e-6);
  for (int round = 0; round < 3; ++round) {
    time("eigen, row-major storage", [&] { for (size_t i = 0; i < s.size(); ++i) C[i].noalias() = A[i] * Bm[i]; });
    time("eigen, column-major", [&] { for (size_t i = 0; i < s.size(); ++i) Cc[i].noalias() = Ac[i] * Bc[i]; });
    if (ob_gemm) time("openblas (1 thread)", [&] { for (size_t i = 0; i < s.size(); ++i)
      ob_gemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, s[i].m, s[i].n, s[i].k, 1.f, A[i].data(), s[i].k, Bm[i].data(), s[i].n, 0.f, C[i].data(), s[i].n); });
    if (bl_gemm) time("blis (1 thread)", [&] { for (size_t i = 0; i < s.size(); ++i)
      bl_gemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, s[i].m, s[i].n, s[i].k, 1.f, A[i].data(), s[i].k, Bm[i].data(), s[i].n, 0.f, C[i].data(), s[i].n); });
    time("libxsmm jit (col-major NN)", [&] { for (size_t i = 0; i < s.size(); ++i)
      if (kx[i]) kx[i](Ac[i].data(), Bc[i].data(), Cc[i].data()); else Cc[i].noalias() = Ac[i] * Bc[i]; });
  }
  int missing = 0; for (auto k : kx) missing += !k;
  std::printf("libxsmm kernels missing (fell back to eigen): %d of %zu\n", missing, s.size());
}
