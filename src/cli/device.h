#pragma once
// --device cpu|cuda, validated: asking for CUDA where there is none is a clear error.
#include <torch/torch.h>

#include <string>

#include "util/error.h"

namespace pcmdm::cli {

inline torch::Device parse_device(const std::string& name) {
  if (name == "cpu") return torch::kCPU;
  if (name == "cuda" || name.rfind("cuda:", 0) == 0) {
    check_input(torch::cuda::is_available(), "--device " + name,
                "CUDA is not available (this build or machine has no CUDA device)");
    return torch::Device(name);
  }
  fail_input("--device", "unknown device '" + name + "' (expected cpu or cuda)");
}

}  // namespace pcmdm::cli
