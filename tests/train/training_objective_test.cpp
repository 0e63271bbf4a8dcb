#include "train/training_objective.h"

#include <gtest/gtest.h>

#include "train/trainer.h"
#include "train_test_data.h"

namespace pcmdm {
namespace {

using testing::synthetic_dataset;
using testing::tiny_run_config;

TEST(TrainingObjective, MaskedMseAveragesOverRealFramesAndDimensionsPerRow) {
  // Row 0: 2 real frames of 2 dims with errors {1, 1, 2, 0} -> 6 / 4 = 1.5; its padding frame
  // (error 10) is ignored. Row 1: 3 real frames, errors all 3 -> 9. Mean over rows: 5.25.
  const torch::Tensor x0 = torch::zeros({2, 3, 2});
  const torch::Tensor x0_hat =
      torch::tensor({1.f, 1.f, 2.f, 0.f, 10.f, 10.f, 3.f, 3.f, 3.f, 3.f, 3.f, 3.f}).view({2, 3, 2});
  const torch::Tensor mask = torch::tensor({1, 1, 0, 1, 1, 1}).to(torch::kBool).view({2, 3});
  EXPECT_NEAR(masked_mse(x0_hat, x0, mask).item<double>(), 5.25, 1e-6);
}

TEST(TrainingObjective, LastFramesTakesTheEndOfEachRowsRealFrames) {
  const torch::Tensor x = torch::arange(2 * 6, torch::kFloat).view({2, 6, 1});  // row r frame t = 6r + t
  const torch::Tensor past = last_frames(x, torch::tensor({4, 6}, torch::kInt64), 2);
  EXPECT_TRUE(past.equal(torch::tensor({2.f, 3.f, 10.f, 11.f}).view({2, 2, 1})));
}

TEST(TrainingObjective, TextDropoutZeroesAboutOneInTenEmbeddings) {
  TrainRng rng(3);
  int64_t dropped = 0, total = 0;
  for (int step = 0; step < 1000; ++step) {
    const StepDraws d = draw_step(rng, 16, 16, 1000, 0.1);
    dropped += (~d.keep_text_first).sum().item<int64_t>() + (~d.keep_text_second).sum().item<int64_t>();
    total += 32;
    EXPECT_TRUE(d.t.min().item<int64_t>() >= 0 && d.t.max().item<int64_t>() <= 999);
  }
  EXPECT_NEAR(double(dropped) / double(total), 0.1, 0.006);  // 32000 draws: sigma 0.0017

  // And the denoiser really sees zeros there (and the encoder's embedding elsewhere).
  Dataset data = synthetic_dataset();
  RunConfig config = make_run_config(data, tiny_run_config(), "synthetic");
  Denoiser denoiser(config.denoiser);
  BuiltinTextEncoder text(config.text_encoder, config.vocabulary);
  TrainingSet set(data, SampleSource::Pairs, 0);
  TrainRng batch_rng(1);
  const TrainBatch batch = set.batch(0, 8, batch_rng);
  StepDraws draws = draw_step(batch_rng, 8, 8, 1000, 0.0);
  draws.keep_text_first = torch::tensor({1, 0, 1, 1, 0, 1, 1, 1}).to(torch::kBool);
  const GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, 1000, torch::kCPU);
  const ObjectiveTerms terms = pair_objective(*denoiser, *text, diffusion, batch, draws, HistorySource::Model);
  for (int r = 0; r < 8; ++r) {
    const bool zero = terms.text_first[r].abs().max().item<float>() == 0.f;
    EXPECT_EQ(zero, r == 1 || r == 4) << "row " << r;
  }
}

TEST(TrainingObjective, HistoryGtUsesRealFramesAndHistoryModelTheDetachedPrediction) {
  Dataset data = synthetic_dataset();
  RunConfig config = make_run_config(data, tiny_run_config(), "synthetic");
  torch::manual_seed(0);
  Denoiser denoiser(config.denoiser);
  BuiltinTextEncoder text(config.text_encoder, config.vocabulary);
  denoiser->eval();  // no dropout: the same noise gives the same prediction again
  text->eval();
  TrainingSet set(data, SampleSource::Pairs, 0);
  TrainRng rng(5);
  const TrainBatch batch = set.batch(0, 6, rng);
  const StepDraws draws = draw_step(rng, 6, 6, 1000, 0.0);
  const GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, 1000, torch::kCPU);
  const torch::Tensor real_end = last_frames(batch.first.x0, batch.first.lengths, 5);

  torch::manual_seed(draws.torch_seed);
  const ObjectiveTerms gt = pair_objective(*denoiser, *text, diffusion, batch, draws, HistorySource::GroundTruth);
  EXPECT_TRUE(gt.past.equal(real_end));

  torch::manual_seed(draws.torch_seed);
  const ObjectiveTerms model = pair_objective(*denoiser, *text, diffusion, batch, draws, HistorySource::Model);
  EXPECT_FALSE(model.past.requires_grad());
  // The model's past is its own prediction of segment 1 from the same noisy input.
  torch::manual_seed(draws.torch_seed);
  const torch::Tensor x_t = diffusion.q_sample(batch.first.x0, draws.t, torch::randn_like(batch.first.x0));
  const torch::Tensor x0_hat =
      denoiser->forward(x_t, draws.t, text->encode(batch.first.texts), {}, {}, batch.first.mask);
  EXPECT_TRUE(torch::allclose(model.past, last_frames(x0_hat, batch.first.lengths, 5), 1e-5, 1e-6));
  EXPECT_GT((model.past - real_end).abs().max().item<float>(), 0.1f);
  // Segment 1 is the same in both; segment 2 differs because its past does.
  EXPECT_FLOAT_EQ(gt.first.item<float>(), model.first.item<float>());
  EXPECT_NE(gt.second.item<float>(), model.second.item<float>());
}

TEST(TrainingObjective, MdmConditionsNoSegmentOnThePast) {
  Dataset data = synthetic_dataset();
  RunConfig base = tiny_run_config();
  base.denoiser.past_frames = 0;
  RunConfig config = make_run_config(data, base, "synthetic");
  Denoiser denoiser(config.denoiser);
  BuiltinTextEncoder text(config.text_encoder, config.vocabulary);
  TrainingSet set(data, SampleSource::Pairs, 0);
  TrainRng rng(2);
  const TrainBatch batch = set.batch(0, 4, rng);
  const StepDraws draws = draw_step(rng, 4, 4, 1000, 0.1);
  const ObjectiveTerms terms = pair_objective(*denoiser, *text, GaussianDiffusion::cosine(1000, 1000, torch::kCPU),
                                              batch, draws, HistorySource::Model);
  EXPECT_FALSE(terms.past.defined());
  EXPECT_NEAR(terms.loss.item<double>(), terms.first.item<double>() + terms.second.item<double>(), 1e-5);
}

}  // namespace
}  // namespace pcmdm
