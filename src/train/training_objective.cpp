#include "train/training_objective.h"

#include "util/error.h"

namespace pcmdm {

// Eq. 7, masked: sum over real frames and dims / (real frames * D), per row; mean over rows.
torch::Tensor masked_mse(const torch::Tensor& x0_hat, const torch::Tensor& x0, const torch::Tensor& mask) {
  const torch::Tensor m = mask.to(x0.dtype()).unsqueeze(-1);  // [B, T, 1]
  const torch::Tensor sq = (x0_hat - x0).pow(2) * m;
  const torch::Tensor per_row = sq.sum({1, 2}) / (m.sum({1, 2}) * double(x0.size(2)));
  return per_row.mean();
}

torch::Tensor weighted_masked_mse(const torch::Tensor& x0_hat, const torch::Tensor& x0, const torch::Tensor& mask,
                                  const torch::Tensor& row_weights) {
  if (!row_weights.defined()) return masked_mse(x0_hat, x0, mask);
  const torch::Tensor m = mask.to(x0.dtype()).unsqueeze(-1);
  const torch::Tensor per_row = ((x0_hat - x0).pow(2) * m).sum({1, 2}) / (m.sum({1, 2}) * double(x0.size(2)));
  return (per_row * row_weights.to(per_row.dtype())).mean();
}

torch::Tensor min_snr_weights(const GaussianDiffusion& diffusion, const torch::Tensor& t, double gamma) {
  std::vector<float> w;
  const auto& ac = diffusion.schedule().alphas_cumprod;
  const torch::Tensor steps = t.to(torch::kCPU, torch::kInt64).contiguous();
  for (int64_t i = 0; i < steps.size(0); ++i) {
    const double a = ac.at(size_t(steps[i].item<int64_t>()));
    w.push_back(float(std::min(a / std::max(1.0 - a, 1e-12), gamma) / gamma));
  }
  return torch::tensor(w, torch::kFloat32).to(t.device());
}

torch::Tensor last_frames(const torch::Tensor& x, const torch::Tensor& lengths, int64_t h) {
  const torch::Tensor offsets = torch::arange(h, lengths.options()).unsqueeze(0);  // [1, h]
  const torch::Tensor index = (lengths.unsqueeze(1) - h + offsets).clamp_min(0);   // [B, h]
  return x.gather(1, index.unsqueeze(-1).expand({x.size(0), h, x.size(2)}));
}

torch::Tensor drop_text(const torch::Tensor& text_emb, const torch::Tensor& keep) {
  return text_emb * keep.to(text_emb.dtype()).unsqueeze(1);
}

StepDraws draw_step(TrainRng& rng, int64_t rows, int64_t pair_rows, int num_timesteps, double text_drop_prob,
                    double history_swap_prob, double history_drop_prob) {
  StepDraws d;
  std::vector<int64_t> t;
  for (int64_t i = 0; i < rows; ++i) t.push_back(int64_t(rng.below(uint64_t(num_timesteps))));
  auto keep = [&](int64_t n) {
    std::vector<uint8_t> k;
    for (int64_t i = 0; i < n; ++i) k.push_back(rng.bernoulli(text_drop_prob) ? 0 : 1);
    return torch::tensor(k, torch::kUInt8).to(torch::kBool).view({n});
  };
  d.t = torch::tensor(t, torch::kInt64).view({rows});
  d.keep_text_first = keep(rows);
  d.keep_text_second = keep(pair_rows);
  d.torch_seed = rng.next() >> 1;  // torch seeds are taken as int64 in places
  if ((history_swap_prob > 0 || history_drop_prob > 0) && pair_rows > 0) {
    std::vector<int64_t> source;
    std::vector<uint8_t> has;
    for (int64_t i = 0; i < pair_rows; ++i) {
      const double u = rng.uniform();
      int64_t from = i;
      if (u < history_swap_prob && pair_rows > 1) {
        from = int64_t(rng.below(uint64_t(pair_rows - 1)));  // any other pair
        if (from >= i) ++from;
      }
      source.push_back(from);
      has.push_back(u >= history_swap_prob && u < history_swap_prob + history_drop_prob ? 0 : 1);
    }
    d.past_source = torch::tensor(source, torch::kInt64);
    d.has_past = torch::tensor(has, torch::kUInt8).to(torch::kBool);
  }
  return d;
}

namespace {

// x_t ~ q(x_t | x_0) with the given noise (or fresh noise), then x0_hat = Y(x_t, t, text, past).
torch::Tensor denoise(DenoiserImpl& denoiser, const GaussianDiffusion& diffusion, const SegmentBatch& seg,
                      const torch::Tensor& t, const torch::Tensor& text_emb, const torch::Tensor& past,
                      const torch::Tensor& noise, const torch::Tensor& has_past = {}) {
  const torch::Tensor x_t = diffusion.q_sample(seg.x0, t, noise.defined() ? noise : torch::randn_like(seg.x0));
  return denoiser.forward(x_t, diffusion.model_timesteps(t), text_emb, past, has_past, seg.mask);
}

}  // namespace

ObjectiveTerms pair_objective(DenoiserImpl& denoiser, BuiltinTextEncoderImpl& text_encoder,
                              const GaussianDiffusion& diffusion, const TrainBatch& batch, const StepDraws& draws,
                              const ObjectiveOptions& options) {
  const HistorySource history = options.history;
  const int64_t rows = batch.first.rows(), pairs = batch.second.rows();
  const int64_t h = denoiser.config().past_frames;
  std::vector<std::string> texts = batch.first.texts;
  texts.insert(texts.end(), batch.second.texts.begin(), batch.second.texts.end());
  const torch::Tensor text_emb = text_encoder.encode(texts);  // one call for both segments

  ObjectiveTerms out;
  out.text_first = drop_text(text_emb.slice(0, 0, rows), draws.keep_text_first);
  const torch::Tensor x0_hat_first =
      denoise(denoiser, diffusion, batch.first, draws.t, out.text_first, {}, draws.noise_first);
  const bool weighted = options.min_snr_gamma > 0;
  const torch::Tensor weights_first =
      weighted ? min_snr_weights(diffusion, draws.t, options.min_snr_gamma) : torch::Tensor();
  out.first = weighted_masked_mse(x0_hat_first, batch.first.x0, batch.first.mask, weights_first);
  const bool geometric = options.geometric.any();
  if (geometric && options.kinematics == nullptr) fail_internal("pair_objective: geometric losses need kinematics");
  auto geometric_of = [&](const torch::Tensor& x0_hat, const SegmentBatch& seg) {
    if (geometric) return geometric_loss(*options.kinematics, x0_hat, seg.x0, seg.mask, options.geometric);
    GeometricTerms none;
    none.position = none.velocity = none.foot_contact = none.total = torch::zeros({}, seg.x0.options());
    return none;
  };
  out.geometric = geometric_of(x0_hat_first, batch.first);
  if (pairs == 0) {
    out.second = torch::zeros_like(out.first);
    out.x0_mse = weighted ? masked_mse(x0_hat_first.detach(), batch.first.x0, batch.first.mask) : out.first.detach();
    out.loss = out.first + out.geometric.total;
    return out;
  }
  const torch::Tensor rows_of_pairs = batch.pair_rows;
  if (h > 0) {  // X^h: the end of segment 1, predicted (detached) or real
    const torch::Tensor source = history == HistorySource::Model ? x0_hat_first.detach() : batch.first.x0;
    out.past =
        last_frames(source.index_select(0, rows_of_pairs), batch.first.lengths.index_select(0, rows_of_pairs), h);
    if (draws.past_source.defined()) out.past = out.past.index_select(0, draws.past_source.to(out.past.device()));
  }
  const torch::Tensor has_past =
      h > 0 && draws.has_past.defined() ? draws.has_past.to(batch.second.x0.device()) : torch::Tensor();
  const torch::Tensor text_second = drop_text(text_emb.slice(0, rows, rows + pairs), draws.keep_text_second);
  const torch::Tensor t_second = draws.t.index_select(0, rows_of_pairs);
  const torch::Tensor x0_hat_second =
      denoise(denoiser, diffusion, batch.second, t_second, text_second, out.past, draws.noise_second, has_past);
  const torch::Tensor weights_second =
      weighted ? min_snr_weights(diffusion, t_second, options.min_snr_gamma) : torch::Tensor();
  out.second = weighted_masked_mse(x0_hat_second, batch.second.x0, batch.second.mask, weights_second);
  if (geometric) {
    const GeometricTerms g2 = geometric_of(x0_hat_second, batch.second);
    out.geometric.position = out.geometric.position + g2.position;
    out.geometric.velocity = out.geometric.velocity + g2.velocity;
    out.geometric.foot_contact = out.geometric.foot_contact + g2.foot_contact;
    out.geometric.total = out.geometric.total + g2.total;
  }
  out.x0_mse = weighted ? (masked_mse(x0_hat_first.detach(), batch.first.x0, batch.first.mask) +
                           masked_mse(x0_hat_second.detach(), batch.second.x0, batch.second.mask))
                        : (out.first + out.second).detach();
  out.loss = out.first + out.second + out.geometric.total;
  return out;
}

}  // namespace pcmdm
