#include "util/heap_policy.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>

namespace pcmdm {
namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Page faults of allocating, touching and freeing a block of `mib` MiB ten times.
long faults_of_reallocating(size_t mib) {
  const size_t bytes = mib << 20;
  const long before = minor_faults();
  for (int i = 0; i < 10; ++i) {
    auto* p = static_cast<volatile char*>(std::malloc(bytes));
    if (!p) return -1;
    for (size_t j = 0; j < bytes; j += 4096) p[j] = char(j);
    std::free(const_cast<char*>(p));
  }
  return minor_faults() - before;
}

// 64 MiB is above the largest mmap threshold glibc adapts to by itself (32 MiB), so with its
// defaults every round maps fresh pages; once freed memory is kept, the same pages are reused.
// (Run as its own process, as ctest does, so that nothing set the heap's options before.)
TEST(HeapPolicy, KeepingFreedMemorySparesThePageFaultsOfEachReallocation) {
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "glibc's allocator only";
#endif
  EXPECT_STREQ(heap_policy_name(), "glibc's default heap");
  const long glibc_defaults = faults_of_reallocating(64);
  keep_freed_heap_memory();
  EXPECT_STREQ(heap_policy_name(), "freed heap memory kept");
  faults_of_reallocating(64);  // the first round faults the pages in once
  const long keeping = faults_of_reallocating(64);
  EXPECT_GT(glibc_defaults, 10 * 16000) << "each 64 MiB block should be faulted in again (16384 pages)";
  EXPECT_GE(keeping, 0);
  EXPECT_LT(keeping, glibc_defaults / 20);
}

}  // namespace
}  // namespace pcmdm
