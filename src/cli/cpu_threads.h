#pragma once
// One owner for the CPU cores (docs/TRAINING.md): LibTorch's OpenMP threads and OpenBLAS's own
// pthreads must not spin against each other. Measured (docs/TRAINING.md): a training step is
// GEMM-bound, so OpenBLAS owning the cores (torch single-threaded: no OpenMP spin-waiting at all)
// is fastest; torch owning them with OpenBLAS single-threaded was 4x slower on a busy machine.
#include <string>

namespace pcmdm {

enum class CpuThreadPolicy {
  BlasOwnsCores,   // torch intra-op threads = 1, OpenBLAS threads = cores (the default: fastest)
  TorchOwnsCores,  // torch intra-op threads = cores, OpenBLAS single-threaded
  Stock,           // leave both as the libraries start
};

// Applies the policy (threads = 0: $PCMDM_THREADS, else the machine's core count). Returns a line describing
// what was set, e.g. "torch threads 2, OpenBLAS threads 1". OpenBLAS is reached through dlsym, so builds
// against another BLAS still work (the BLAS part is then skipped).
std::string configure_cpu_threads(CpuThreadPolicy policy = CpuThreadPolicy::BlasOwnsCores, int threads = 0);
CpuThreadPolicy parse_cpu_thread_policy(const std::string& name,
                                        const std::string& where);  // torch|blas|stock

}  // namespace pcmdm
