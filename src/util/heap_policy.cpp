#include "util/heap_policy.h"

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pcmdm {

namespace {
bool kept = false;
}  // namespace

void keep_freed_heap_memory() {
  kept = true;
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 128 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

const char* heap_policy_name() { return kept ? "freed heap memory kept" : "glibc's default heap"; }

}  // namespace pcmdm
