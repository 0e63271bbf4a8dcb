#pragma once
// Seeded Gaussian noise. Drawn on the CPU from one generator and then moved to the device, so a
// seed gives the same motion on every run of the same build, whatever the device.
#include <torch/torch.h>

#include <cstdint>

namespace pcmdm {

class NoiseSource {
 public:
  NoiseSource(uint64_t seed, torch::Device device);
  torch::Tensor randn(torch::IntArrayRef shape);

 private:
  torch::Generator generator_;
  torch::Device device_;
};

}  // namespace pcmdm
