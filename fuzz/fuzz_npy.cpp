// parse_npy, every conversion of what parsed, and serialize_npy round trips byte for byte.
#include "fuzz_input.h"
#include "io/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    const pcmdm::NpyArray a = pcmdm::parse_npy(bytes, "fuzz.npy");
    if (a.dtype == pcmdm::NpyDtype::Unicode)
      a.as_strings();
    else
      a.as_double(), a.as_int64();
    const pcmdm::NpyArray b = pcmdm::parse_npy(pcmdm::serialize_npy(a), "fuzz.npy (written)");
    if (b.shape != a.shape || b.data != a.data || b.dtype != a.dtype)
      pcmdm::fuzz::finding("serialize_npy does not round trip");
  });
}
