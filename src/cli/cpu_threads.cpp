#include "cli/cpu_threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <cstdlib>
#include <thread>

#include "util/error.h"

namespace pcmdm {
namespace {

// openblas_set_num_threads from whatever BLAS the process loaded; false when it is not OpenBLAS.
bool set_openblas_threads(int n) {
  using SetThreads = void (*)(int);
  auto fn = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (fn == nullptr) return false;
  fn(n);
  return true;
}

}  // namespace

std::string configure_cpu_threads(CpuThreadPolicy policy, int threads) {
  int cores = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  if (const char* env = std::getenv("PCMDM_THREADS"); env != nullptr && threads <= 0 && std::atoi(env) > 0)
    cores = std::atoi(env);
  if (policy == CpuThreadPolicy::Stock)
    return "torch threads " + std::to_string(torch::get_num_threads()) + ", OpenBLAS threads as started";
  const int torch_threads = policy == CpuThreadPolicy::TorchOwnsCores ? cores : 1;
  const int blas_threads = policy == CpuThreadPolicy::TorchOwnsCores ? 1 : cores;
  torch::set_num_threads(torch_threads);
  const bool blas = set_openblas_threads(blas_threads);
  return "torch threads " + std::to_string(torch_threads) + ", " +
         (blas ? "OpenBLAS threads " + std::to_string(blas_threads) : std::string("BLAS threads untouched"));
}

CpuThreadPolicy parse_cpu_thread_policy(const std::string& name, const std::string& where) {
  if (name == "torch") return CpuThreadPolicy::TorchOwnsCores;
  if (name == "blas") return CpuThreadPolicy::BlasOwnsCores;
  if (name == "stock") return CpuThreadPolicy::Stock;
  fail_input(where, "unknown thread policy '" + name + "' (expected torch, blas or stock)");
}

}  // namespace pcmdm
