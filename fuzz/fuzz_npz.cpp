// parse_npz (libzip from memory, then parse_npy on every member).
#include "fuzz_input.h"
#include "io/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    for (const auto& [name, array] : pcmdm::parse_npz(bytes, "fuzz.npz"))
      if (array.dtype != pcmdm::NpyDtype::Unicode) array.as_float();
  });
}
