#pragma once
// One owner of the cores: LibTorch's intra-op threads = the core count, and OpenBLAS (which
// LibTorch calls for GEMMs) single-threaded inside them, so the two pools never spin against each
// other (measured ~4x slower otherwise, DESIGN.md section 5). PCMDM_THREADS overrides the count.
namespace pcmdm::cli {
void configure_threads();
}  // namespace pcmdm::cli
