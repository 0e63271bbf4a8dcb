// Times the denoiser on the CPU (or a GPU): one forward pass of 6 sequences of 97 tokens (z_t,
// 5 past frames, separator, 90 frames: one compositional step of 3 prompts with CFG), and one
// training step of batch 32 (forward, backward, Adam). Prints one markdown table row per config:
// the median wall time and the median process CPU time (all threads), which stays meaningful
// when other jobs share the cores.
//
//   denoiser_forward [--threads N] [--blas-threads N] [--reps N] [--device cpu|cuda] CONFIG.json...
#include <dlfcn.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "model/denoiser.h"
#include "util/error.h"

namespace {

using Clock = std::chrono::steady_clock;

void set_openblas_threads(int n) {
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(n);
}

double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

struct Timing {
  double wall_ms, cpu_ms;
};

template <class F>
Timing median_ms(int reps, torch::Device device, F&& f) {
  f();  // warm-up
  std::vector<double> wall, cpu;
  for (int i = 0; i < reps; ++i) {
    const auto start = Clock::now();
    const double cpu_start = cpu_ms();
    f();
    if (device.is_cuda()) torch::cuda::synchronize();
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    cpu.push_back(cpu_ms() - cpu_start);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

void bench(const std::string& path, int reps, torch::Device device) {
  pcmdm::DenoiserConfig cfg = pcmdm::DenoiserConfig::from_file(path);
  cfg.feature_dim = 135;
  cfg.text_dim = 512;
  const int64_t frames = 90, h = cfg.past_frames;
  torch::manual_seed(0);
  pcmdm::Denoiser model(cfg);
  model->to(device);
  const auto opts = torch::TensorOptions().device(device);
  const auto inputs = [&](int64_t b) {
    return std::make_tuple(
        torch::randn({b, frames, cfg.feature_dim}, opts), torch::randint(0, 1000, {b}, opts.dtype(torch::kInt64)),
        torch::randn({b, cfg.text_dim}, opts), h > 0 ? torch::randn({b, h, cfg.feature_dim}, opts) : torch::Tensor());
  };

  model->eval();
  const auto [x6, t6, c6, p6] = inputs(6);
  const Timing forward = median_ms(reps, device, [&] {
    torch::NoGradGuard no_grad;
    model->forward(x6, t6, c6, p6);
  });

  model->train();
  const auto [x32, t32, c32, p32] = inputs(32);
  const torch::Tensor target = torch::randn_like(x32);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(1e-4));
  const Timing train = median_ms(std::max(3, reps / 4), device, [&] {
    const torch::Tensor loss = torch::mse_loss(model->forward(x32, t32, c32, p32), target);
    opt.zero_grad();
    loss.backward();
    opt.step();
  });

  int64_t params = 0;
  for (const auto& p : model->parameters()) params += p.numel();
  std::printf("| %s | %d / %d / %d | %.2f M | %.1f ms (cpu %.1f ms) | %.2f s (cpu %.2f s) |\n", path.c_str(),
              cfg.latent_dim, cfg.num_layers, cfg.ff_dim, params / 1e6, forward.wall_ms, forward.cpu_ms,
              train.wall_ms / 1000.0, train.cpu_ms / 1000.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0, blas_threads = 0, reps = 20;
  std::string device_name = "cpu";
  std::vector<std::string> configs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--threads" && has_value)
      threads = std::atoi(argv[++i]);
    else if (a == "--blas-threads" && has_value)
      blas_threads = std::atoi(argv[++i]);
    else if (a == "--reps" && has_value)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--device" && has_value)
      device_name = argv[++i];
    else
      configs.push_back(a);
  }
  try {
    if (threads > 0) torch::set_num_threads(threads);
    if (blas_threads > 0) set_openblas_threads(blas_threads);
    pcmdm::check_input(device_name == "cpu" || (device_name == "cuda" && torch::cuda::is_available()), "--device",
                       "\"" + device_name + "\" is not available");
    const torch::Device device = device_name == "cuda" ? torch::kCUDA : torch::kCPU;
    std::printf("torch threads %d, device %s\n\n", torch::get_num_threads(), device_name.c_str());
    std::printf("| config | latent / layers / FF | parameters | forward, 6 x 97 tokens | train step, batch 32 |\n");
    std::printf("|---|---|---|---|---|\n");
    for (const std::string& c : configs) bench(c, reps, device);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "denoiser_forward: %s\n", e.what());
    return 2;
  }
  return 0;
}
