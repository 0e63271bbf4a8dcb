#pragma once
// How the C heap treats freed memory. glibc hands freed blocks above its mmap threshold back to
// the kernel at once, and trims the free top of the heap above its trim threshold (both start at
// 128 KiB and adapt, up to 32 MiB). A denoiser forward frees and re-allocates the same activations
// (hundreds of KiB to a few MiB) dozens of times, so each call page-faults many of them in again:
// with glibc's defaults the 256/8 forward took 1.7x as long (docs/PERFORMANCE.md, "Allocator").
// Keeping freed memory trades that for a resident size that stays near its peak. glibc only;
// elsewhere this does nothing.
namespace pcmdm {

// mmap only blocks over 128 MiB (a loaded data set, not an activation) and trim the heap only when
// over 256 MiB of its top is free. Call once, early (`pcmdm` does in main, unless the environment
// sets PCMDM_GLIBC_HEAP).
void keep_freed_heap_memory();

// "freed heap memory kept" once keep_freed_heap_memory() has run, else "glibc's default heap".
const char* heap_policy_name();

}  // namespace pcmdm
