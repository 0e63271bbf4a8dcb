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

torch::Tensor last_frames(const torch::Tensor& x, const torch::Tensor& lengths, int64_t h) {
  const torch::Tensor offsets = torch::arange(h, lengths.options()).unsqueeze(0);  // [1, h]
  const torch::Tensor index = (lengths.unsqueeze(1) - h + offsets).clamp_min(0);   // [B, h]
  return x.gather(1, index.unsqueeze(-1).expand({x.size(0), h, x.size(2)}));
}

torch::Tensor drop_text(const torch::Tensor& text_emb, const torch::Tensor& keep) {
  return text_emb * keep.to(text_emb.dtype()).unsqueeze(1);
}

StepDraws draw_step(TrainRng& rng, int64_t rows, int64_t pair_rows, int num_timesteps,
                    double text_drop_prob) {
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
  return d;
}

namespace {

// x_t ~ q(x_t | x_0) with the given noise (or fresh noise), then x0_hat = Y(x_t, t, text, past).
torch::Tensor denoise(DenoiserImpl& denoiser, const GaussianDiffusion& diffusion, const SegmentBatch& seg,
                      const torch::Tensor& t, const torch::Tensor& text_emb, const torch::Tensor& past,
                      const torch::Tensor& noise) {
  const torch::Tensor x_t =
      diffusion.q_sample(seg.x0, t, noise.defined() ? noise : torch::randn_like(seg.x0));
  return denoiser.forward(x_t, diffusion.model_timesteps(t), text_emb, past, {}, seg.mask);
}

}  // namespace

ObjectiveTerms pair_objective(DenoiserImpl& denoiser, BuiltinTextEncoderImpl& text_encoder,
                              const GaussianDiffusion& diffusion, const TrainBatch& batch,
                              const StepDraws& draws, HistorySource history) {
  const int64_t rows = batch.first.rows(), pairs = batch.second.rows();
  const int64_t h = denoiser.config().past_frames;
  std::vector<std::string> texts = batch.first.texts;
  texts.insert(texts.end(), batch.second.texts.begin(), batch.second.texts.end());
  const torch::Tensor text_emb = text_encoder.encode(texts);  // one call for both segments

  ObjectiveTerms out;
  out.text_first = drop_text(text_emb.slice(0, 0, rows), draws.keep_text_first);
  const torch::Tensor x0_hat_first = denoise(denoiser, diffusion, batch.first, draws.t, out.text_first, {},
                                               draws.noise_first);
  out.first = masked_mse(x0_hat_first, batch.first.x0, batch.first.mask);
  if (pairs == 0) {
    out.second = torch::zeros_like(out.first);
    out.loss = out.first;
    return out;
  }
  const torch::Tensor rows_of_pairs = batch.pair_rows;
  if (h > 0) {  // X^h: the end of segment 1, predicted (detached) or real
    const torch::Tensor source = history == HistorySource::Model ? x0_hat_first.detach() : batch.first.x0;
    out.past = last_frames(source.index_select(0, rows_of_pairs),
                           batch.first.lengths.index_select(0, rows_of_pairs), h);
  }
  const torch::Tensor text_second = drop_text(text_emb.slice(0, rows, rows + pairs), draws.keep_text_second);
  const torch::Tensor x0_hat_second = denoise(denoiser, diffusion, batch.second,
                                              draws.t.index_select(0, rows_of_pairs), text_second, out.past,
                                              draws.noise_second);
  out.second = masked_mse(x0_hat_second, batch.second.x0, batch.second.mask);
  out.loss = out.first + out.second;
  return out;
}

}  // namespace pcmdm
