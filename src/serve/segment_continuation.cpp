#include "serve/segment_continuation.h"

#include "sampling/denoise_loop.h"
#include "sampling/inpainting_sampler.h"
#include "sampling/sampler.h"
#include "util/error.h"

namespace pcmdm {

double revision_weight(int j, int revise_frames) { return double(j + 1) / double(revise_frames + 1); }

static torch::Tensor revision_weights(int revise_frames, const torch::TensorOptions& options) {
  std::vector<float> w;
  for (int j = 0; j < revise_frames; ++j) w.push_back(float(revision_weight(j, revise_frames)));
  return torch::tensor(w).to(options).view({1, revise_frames, 1});
}

Continuation continue_canvas(X0Predictor& model, const ReverseProcess& reverse, const torch::Tensor& canvas,
                             const torch::Tensor& text_emb, int n_frames, const ContinuationOptions& options,
                             NoiseSource& noise, const std::function<void()>& on_step) {
  const auto step = [&] {
    if (on_step) on_step();
  };
  const int64_t dim = model.feature_dim();
  const int64_t T = canvas.defined() ? canvas.size(0) : 0;
  Continuation out;
  if (T == 0) {  // the first segment has no past and nothing to inpaint from
    auto input = segment_input(model, noise.randn({1, n_frames, dim}), text_emb, {});
    out.canvas = denoise(model, reverse, input, noise, nullptr, step)[0];
    return out;
  }
  const int r = options.revise_frames, k = options.inpaint_frames, h = model.past_frames();
  check_input(r >= 0 && k >= 0, "continuation", "revise and inpaint frames must be >= 0");
  check_input(T - r >= std::max(k, 1), "continuation",
              "the motion so far (" + std::to_string(T) + " frames) is too short to revise " + std::to_string(r) +
                  " frames and inpaint " + std::to_string(k));
  const torch::Tensor kept = canvas.narrow(0, 0, T - r);  // frames that stay as they are
  const torch::Tensor past = options.use_past && h > 0 ? last_frames(kept, h) : torch::Tensor();  // X^h
  const torch::Tensor known = k > 0 ? last_frames(kept, k) : torch::Tensor();                     // X^ref's known part
  const torch::Tensor shown = r > 0 ? canvas.narrow(0, T - r, r).unsqueeze(0) : torch::Tensor();
  const torch::Tensor w = r > 0 ? revision_weights(r, canvas.options()) : torch::Tensor();

  auto x_T = noise.randn({1, k + r + n_frames, dim});  // window: [k known][r revised][L new]
  auto input = segment_input(model, x_T, text_emb, past);
  auto edit = [&](torch::Tensor& x0_hat) {
    if (k > 0) overwrite_known_frames(x0_hat, known);  // Eq. 8b
    if (r > 0) {
      auto revised = x0_hat.narrow(1, k, r);
      revised.copy_(shown + w * (revised - shown));  // crossfade from what was shown to the new prompt
    }
  };
  auto y0 = denoise(model, reverse, input, noise, edit, step)[0];
  if (k > 0) {
    out.known_frames = known[0];
    out.inpainted_prefix = y0.narrow(0, 0, k).clone();
  }
  out.canvas = torch::cat({kept, y0.narrow(0, k, r + n_frames)}, 0);
  out.first_changed_frame = int(T - r);
  return out;
}

}  // namespace pcmdm
