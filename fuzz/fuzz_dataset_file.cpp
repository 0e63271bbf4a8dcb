// parse_dataset: a prepared .pcd file as `pcmdm train --data` loads it.
#include "data/dataset_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    const pcmdm::Dataset d = pcmdm::parse_dataset(bytes, "fuzz.pcd");
    pcmdm::parse_dataset(pcmdm::serialize_dataset(d), "fuzz.pcd (written)");
  });
}
