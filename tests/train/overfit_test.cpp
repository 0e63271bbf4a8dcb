// The whole training loop learns: a tiny model fitting a handful of real Bandai clips (and the
// synthetic motions, which need no ../shared) lowers the Eq. 7 loss by a large factor in a few
// hundred steps. One pair per text: with several pairs under one text the loss at large t cannot
// fall below their spread, which is the data's, not the trainer's, limit.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "train/trainer.h"
#include "train_test_data.h"

namespace pcmdm {
namespace {

double mean_loss(const std::vector<LossRecord>& log, size_t first, size_t count) {
  double s = 0;
  for (size_t i = first; i < first + count; ++i) s += log[i].loss;
  return s / double(count);
}

// 300 steps of a tiny network (latent 64, 1 layer) on `data`; returns the mean loss of steps
// 1-10 over that of steps 251-300.
double overfit_ratio(const Dataset& data, const std::string& tag) {
  RunConfig c = testing::tiny_run_config(0.0);
  c.denoiser.latent_dim = 64;
  c.denoiser.ff_dim = 128;
  c.train.steps = 300;
  c.train.save_every = 1000;
  c.train.batch_size = 8;
  c.train.lr = 2e-3;
  c.train.text_drop_prob = 0.0;
  const std::string dir = testing::make_temp_dir(tag);
  std::filesystem::remove_all(dir);
  Trainer trainer(data, make_run_config(data, c, tag), dir, torch::kCPU);
  trainer.start();
  EXPECT_EQ(trainer.run().status, TrainResult::Status::Finished);
  const std::vector<LossRecord> log = read_loss_log(dir + "/loss.csv", 1000);
  std::filesystem::remove_all(dir);
  if (log.size() != 300u) return 0;
  const double start = mean_loss(log, 0, 10), end = mean_loss(log, 250, 50);
  std::fprintf(stderr, "%zu pairs of %d dims: loss %.4f (steps 1-10) -> %.4f (steps 251-300)\n", data.pairs.size(),
               data.dim, start, end);
  return start / end;
}

TEST(Overfit, TinyModelFitsAFewRealClips) {
  const Dataset data = testing::bandai_dataset(
      {"walk_normal_001", "run_normal_001", "wave-right-hand_normal_001", "raise-up-both-hands_normal_001"}, 30, 40);
  if (data.name.empty()) GTEST_SKIP() << "../shared not found (set PCMDM_SHARED): no Bandai clips";
  ASSERT_GE(data.pairs.size(), 2u);
  EXPECT_GT(overfit_ratio(data, "overfit-bandai"), 5.0);
}

TEST(Overfit, TinyModelFitsSyntheticMotions) {
  EXPECT_GT(overfit_ratio(testing::synthetic_dataset(2, 1), "overfit-synthetic"), 5.0);
}

}  // namespace
}  // namespace pcmdm
