#include "sampling/noise.h"

#include <ATen/CPUGeneratorImpl.h>

namespace pcmdm {

NoiseSource::NoiseSource(uint64_t seed, torch::Device device)
    : generator_(at::detail::createCPUGenerator(seed)), device_(device) {}

torch::Tensor NoiseSource::randn(torch::IntArrayRef shape) {
  auto noise = torch::randn(shape, generator_, torch::kFloat32);
  return device_.is_cpu() ? noise : noise.to(device_);
}

}  // namespace pcmdm
