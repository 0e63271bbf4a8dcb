#include "cli/threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <cstdlib>
#include <thread>

namespace pcmdm::cli {

void configure_threads() {
  int n = int(std::thread::hardware_concurrency());
  if (const char* env = std::getenv("PCMDM_THREADS")) n = std::atoi(env);
  if (n < 1) n = 1;
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
  torch::set_num_threads(n);
}

}  // namespace pcmdm::cli
