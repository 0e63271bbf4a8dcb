#include "text/sinusoidal_positions.h"

#include <cmath>

namespace pcmdm {

torch::Tensor sinusoidal_positions(int64_t length, int64_t d) {
  using torch::indexing::Slice;
  const torch::Tensor pos = torch::arange(length, torch::kDouble).unsqueeze(1);
  const torch::Tensor freq = torch::exp(torch::arange(0, d, 2, torch::kDouble) * (-std::log(10000.0) / double(d)));
  torch::Tensor pe = torch::zeros({length, d}, torch::kDouble);
  pe.index_put_({Slice(), Slice(0, d, 2)}, torch::sin(pos * freq));
  pe.index_put_({Slice(), Slice(1, d, 2)}, torch::cos(pos * freq));
  return pe.to(torch::kFloat);
}

}  // namespace pcmdm
