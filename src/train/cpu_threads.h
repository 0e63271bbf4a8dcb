#pragma once
// One owner for the CPU cores (DESIGN.md section 5): LibTorch's OpenMP threads and OpenBLAS's own
// pthreads spin against each other with the stock settings. See docs/TRAINING.md for the
// measurements behind the default.
#include <string>

namespace pcmdm {

enum class CpuThreadPolicy {
  TorchOwnsCores,  // torch intra-op threads = cores, OpenBLAS single-threaded (the default)
  BlasOwnsCores,   // torch intra-op threads = 1, OpenBLAS threads = cores
  Stock,           // leave both as the libraries start
};

// Applies the policy (threads = 0: $PCMDM_THREADS, else the machine's core count). Returns a line describing what was
// set, e.g. "torch threads 2, OpenBLAS threads 1". OpenBLAS is reached through dlsym, so builds
// against another BLAS still work (the BLAS part is then skipped).
std::string configure_cpu_threads(CpuThreadPolicy policy = CpuThreadPolicy::TorchOwnsCores, int threads = 0);
CpuThreadPolicy parse_cpu_thread_policy(const std::string& name, const std::string& where);  // torch|blas|stock

}  // namespace pcmdm
