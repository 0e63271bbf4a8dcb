#include "sampling/sampler_options.h"

namespace pcmdm {

std::vector<std::string> sampler_names() {
  return {"independent", "autoregressive", "inpainting", "compositional"};
}

}  // namespace pcmdm
