// Whether bfloat16 pays on this CPU (issue 15: "bf16 on the CPU"): times torch::linear in float32
// and in bfloat16 on the shapes of the shipped model's training step (a batch of 32 pairs, about
// 6,200 tokens: the QKV, output and feed-forward projections) and of the paper-size model, with
// the cores configured as `pcmdm train` configures them, and prints GFLOP/s of each and the ratio.
// oneDNN has fast bf16 kernels only where the CPU has AVX512_BF16 or AMX; elsewhere LibTorch
// falls back to a reference loop (docs/TRAINING.md, "bf16 on the CPU").
//
//   pcmdm_bf16_matmul [--seconds S]    (S per shape and precision, default 1)
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "cli/cpu_threads.h"

namespace {

bool cpu_flag(const std::string& flag) {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("flags", 0) == 0) return (line + " ").find(" " + flag + " ") != std::string::npos;
  return false;
}

struct Shape {
  const char* what;
  int64_t tokens, in, out;
};

}  // namespace

int main(int argc, char** argv) {
  double seconds = 1.0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: pcmdm_bf16_matmul [--seconds S]\n");
      return 2;
    }
  }
  if (!(seconds > 0 && seconds <= 60)) {
    std::fprintf(stderr, "pcmdm_bf16_matmul: --seconds must be in (0, 60]\n");
    return 2;
  }
  const std::string threads = pcmdm::configure_cpu_threads();
  std::printf("cpu threads: %s; CPU flags: avx512f %s, avx512_bf16 %s, amx_bf16 %s\n", threads.c_str(),
              cpu_flag("avx512f") ? "yes" : "no", cpu_flag("avx512_bf16") ? "yes" : "no",
              cpu_flag("amx_bf16") ? "yes" : "no");
  torch::NoGradGuard no_grad;
  torch::manual_seed(0);
  const Shape shapes[] = {{"small: QKV projection", 6208, 128, 384},
                          {"small: feed-forward in", 6208, 128, 512},
                          {"small: feed-forward out", 6208, 512, 128},
                          {"paper: feed-forward in", 6208, 512, 1024},
                          {"paper: feed-forward out", 6208, 1024, 512}};
  std::printf("%-26s %-18s %12s %12s %10s\n", "shape", "tokens x in -> out", "fp32 GFLOP/s", "bf16 GFLOP/s",
              "bf16/fp32");
  for (const Shape& s : shapes) {
    const torch::Tensor x = torch::randn({s.tokens, s.in}), w = torch::randn({s.out, s.in});
    const torch::Tensor xb = x.to(torch::kBFloat16), wb = w.to(torch::kBFloat16);
    auto per_call = [&](const torch::Tensor& a, const torch::Tensor& b) {
      torch::linear(a, b);  // warm-up: kernel selection, first-touch of the output
      using clock = std::chrono::steady_clock;
      const auto t0 = clock::now();
      int calls = 0;
      double elapsed = 0;
      do {
        torch::linear(a, b);
        ++calls;
        elapsed = std::chrono::duration<double>(clock::now() - t0).count();
      } while (elapsed < seconds);
      return elapsed / calls;
    };
    const double fp32 = per_call(x, w), bf16 = per_call(xb, wb), flops = 2.0 * s.tokens * s.in * s.out;
    char dims[32];
    std::snprintf(dims, sizeof dims, "%ldx%ld -> %ld", long(s.tokens), long(s.in), long(s.out));
    std::printf("%-26s %-18s %12.1f %12.1f %10.2f\n", s.what, dims, flops / fp32 / 1e9, flops / bf16 / 1e9,
                fp32 / bf16);
  }
  return 0;
}
