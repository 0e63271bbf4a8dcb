#include "sampling/denoise_loop.h"

namespace pcmdm {

torch::Tensor denoise(X0Predictor& model, const ReverseProcess& reverse, DenoiserInput input, NoiseSource& noise,
                      const X0Edit& edit, const std::function<void()>& on_step) {
  for (int64_t t = reverse.num_steps() - 1; t >= 0; --t) {
    torch::Tensor x0_hat = model.predict_x0(input, t);
    if (edit) edit(x0_hat);
    input.x_t = reverse.step(input.x_t, x0_hat, t, noise);
    on_step();
  }
  return input.x_t;
}

DenoiserInput segment_input(const X0Predictor& model, torch::Tensor x_T, const torch::Tensor& text_emb,
                            const torch::Tensor& past) {
  DenoiserInput in{std::move(x_T), text_emb.unsqueeze(0), {}, {}, {}};
  const int h = model.past_frames();
  if (h == 0) return in;  // MDM: no past encoder
  auto bool_opts = torch::dtype(torch::kBool).device(in.x_t.device());
  if (past.defined()) {
    in.past = past;
    in.has_past = torch::ones({1}, bool_opts);
  } else {
    in.past = torch::zeros({1, h, in.x_t.size(2)}, in.x_t.options());
    in.has_past = torch::zeros({1}, bool_opts);
  }
  return in;
}

}  // namespace pcmdm
