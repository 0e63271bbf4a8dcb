#include "train/batch_shard.h"

#include <gtest/gtest.h>

#include "train/trainer.h"
#include "train_test_data.h"

namespace pcmdm {
namespace {

using testing::synthetic_dataset;
using testing::tiny_run_config;

// Clips and pairs mixed, so that ranks get different numbers of pair rows.
TrainingSet mixed_set(const Dataset& data) { return TrainingSet(data, SampleSource::Both, 5); }

StepDraws global_draws(TrainingSet& set, const BatchPlan& plan, TrainRng& rng) {
  StepDraws d = draw_step(rng, plan.rows(), int64_t(plan.pair_rows.size()), 1000, 0.3);
  torch::manual_seed(int64_t(d.torch_seed));
  d.noise_first = torch::randn({plan.rows(), set.longest_first(plan), set.dim()});
  if (!plan.pair_rows.empty())
    d.noise_second = torch::randn({int64_t(plan.pair_rows.size()), set.longest_second(plan), set.dim()});
  return d;
}

TEST(BatchShard, ShardsOfAPlanAreTheRowsOfTheWholeBatch) {
  const Dataset data = synthetic_dataset(3, 4);
  TrainingSet set = mixed_set(data);
  TrainRng rng(11);
  const BatchPlan plan = set.plan(2, 8, rng);
  const TrainBatch whole = set.materialise(plan, 0, plan.rows());
  const StepDraws global = global_draws(set, plan, rng);
  int64_t pairs_seen = 0;
  for (int rank = 0; rank < 4; ++rank) {
    const StepShard s = shard_step(set, plan, global, rank, 4);
    ASSERT_EQ(s.batch.first.rows(), 2);
    for (int64_t r = 0; r < 2; ++r) {
      const int64_t g = 2 * rank + r, n = s.batch.first.lengths[r].item<int64_t>();
      EXPECT_EQ(n, whole.first.lengths[g].item<int64_t>());
      EXPECT_EQ(s.batch.first.texts[size_t(r)], whole.first.texts[size_t(g)]);
      EXPECT_TRUE(s.batch.first.x0[r].slice(0, 0, n).equal(whole.first.x0[g].slice(0, 0, n)));
      EXPECT_TRUE(s.draws.noise_first[r].slice(0, 0, n).equal(global.noise_first[g].slice(0, 0, n)));
      EXPECT_EQ(s.draws.t[r].item<int64_t>(), global.t[g].item<int64_t>());
    }
    for (int64_t p = 0; p < s.batch.second.rows(); ++p) {
      const int64_t g = pairs_seen + p, n = s.batch.second.lengths[p].item<int64_t>();
      EXPECT_EQ(whole.pair_rows[g].item<int64_t>(), 2 * rank + s.batch.pair_rows[p].item<int64_t>());
      EXPECT_TRUE(s.batch.second.x0[p].slice(0, 0, n).equal(whole.second.x0[g].slice(0, 0, n)));
      EXPECT_TRUE(s.draws.noise_second[p].slice(0, 0, n).equal(global.noise_second[g].slice(0, 0, n)));
      EXPECT_EQ(s.draws.keep_text_second[p].item<bool>(), global.keep_text_second[g].item<bool>());
    }
    pairs_seen += s.batch.second.rows();
    EXPECT_DOUBLE_EQ(s.second_weight, double(s.batch.second.rows()) * 4 / double(whole.second.rows()));
  }
  EXPECT_EQ(pairs_seen, whole.second.rows());
}

// The heart of data-parallel training: the mean over ranks of their weighted losses, and of their
// gradients, is the loss and the gradient of one process on the whole batch.
TEST(BatchShard, MeanOverRanksIsTheWholeBatchLossAndGradient) {
  const Dataset data = synthetic_dataset(3, 4);
  RunConfig config = make_run_config(data, tiny_run_config(0.0), "synthetic.pcd");
  torch::manual_seed(1);
  Denoiser denoiser(config.denoiser);
  BuiltinTextEncoder text(config.text_encoder, config.vocabulary);
  const GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, 1000, torch::kCPU);
  TrainingSet set = mixed_set(data);
  TrainRng rng(3);
  const BatchPlan plan = set.plan(1, 8, rng);
  const StepDraws global = global_draws(set, plan, rng);
  ASSERT_GT(plan.pair_rows.size(), 0u);
  ASSERT_LT(plan.pair_rows.size(), 8u);

  auto gradients = [&](const torch::Tensor& loss) {
    denoiser->zero_grad();
    text->zero_grad();
    loss.backward();
    std::vector<torch::Tensor> g;
    for (auto* module : {static_cast<torch::nn::Module*>(denoiser.get()), static_cast<torch::nn::Module*>(text.get())})
      for (const auto& p : module->parameters())
        g.push_back(p.grad().defined() ? p.grad().clone() : torch::zeros_like(p));
    return g;
  };
  const TrainBatch whole = set.materialise(plan, 0, plan.rows());
  const torch::Tensor whole_loss =
      pair_objective(*denoiser, *text, diffusion, whole, global, HistorySource::Model).loss;
  const std::vector<torch::Tensor> whole_grad = gradients(whole_loss);

  double mean_loss = 0;
  std::vector<torch::Tensor> mean_grad;
  for (int rank = 0; rank < 2; ++rank) {
    const StepShard s = shard_step(set, plan, global, rank, 2);
    const ObjectiveTerms terms = pair_objective(*denoiser, *text, diffusion, s.batch, s.draws, HistorySource::Model);
    const torch::Tensor loss = terms.first + terms.second * s.second_weight;
    mean_loss += loss.item<double>() / 2;
    const std::vector<torch::Tensor> g = gradients(loss);
    for (size_t i = 0; i < g.size(); ++i) {
      if (rank == 0)
        mean_grad.push_back(g[i] / 2);
      else
        mean_grad[i] += g[i] / 2;
    }
  }
  EXPECT_NEAR(mean_loss, whole_loss.item<double>(), 1e-5);
  for (size_t i = 0; i < whole_grad.size(); ++i)
    EXPECT_TRUE(torch::allclose(mean_grad[i], whole_grad[i], 1e-4, 1e-6)) << "parameter " << i;
}

}  // namespace
}  // namespace pcmdm
