// The training recipe beyond the authors' (docs/TRAINING.md "Recipe"): the weights' moving
// average, the learning-rate schedule, MDM's geometric losses, min-SNR weighting, history
// augmentation and the validation measures, all resumable bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "model/motion_model.h"
#include "motion/features.h"
#include "motion/motion.h"
#include "test_support.h"
#include "train/geometric_loss.h"
#include "train/trainer.h"
#include "train_test_data.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using testing::synthetic_dataset;
using testing::tiny_run_config;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& tag) {
  const std::string dir = testing::make_temp_dir(tag);
  fs::remove_all(dir);
  return dir;
}

RunConfig full_recipe(const Dataset& data, int64_t steps) {
  RunConfig c = tiny_run_config(0.1);
  c.train.steps = steps;
  c.train.save_every = 100;
  c.train.seed = 5;
  c.train.ema_decay = 0.9;
  c.train.warmup_steps = 3;
  c.train.lr_schedule = "cosine";
  c.train.lr_decay_steps = 6;
  c.train.min_lr = 1e-5;
  c.train.lambda_pos = 1, c.train.lambda_vel = 10, c.train.lambda_fc = 10;
  c.train.min_snr_gamma = 5;
  c.train.history_swap_prob = 0.3, c.train.history_drop_prob = 0.2;
  c.train.val_every = 2;
  return make_run_config(data, c, "synthetic.pcd");
}

Dataset with_validation_pairs() {
  Dataset d = synthetic_dataset(3, 3);
  d.pairs[0].split = d.pairs[4].split = Split::Val;
  return d;
}

TEST(Recipe, LearningRateWarmsUpThenFollowsTheCosine) {
  TrainOptions o;
  o.lr = 1e-3, o.warmup_steps = 10, o.lr_schedule = "cosine", o.lr_decay_steps = 100, o.min_lr = 1e-5;
  EXPECT_NEAR(o.lr_at(1), 1e-3 * 0.1 * (1e-5 + 0.5 * (1e-3 - 1e-5) * (1 + std::cos(M_PI * 0.01))) / 1e-3, 1e-12);
  EXPECT_NEAR(o.lr_at(50), 1e-5 + 0.5 * (1e-3 - 1e-5), 1e-12);
  EXPECT_DOUBLE_EQ(o.lr_at(100), 1e-5);
  EXPECT_DOUBLE_EQ(o.lr_at(1000), 1e-5);  // flat after the decay
  TrainOptions constant;
  EXPECT_DOUBLE_EQ(constant.lr_at(7), constant.lr);
}

TEST(Recipe, FullRecipeResumesBitIdenticalIncludingTheMovingAverage) {
  const Dataset data = with_validation_pairs();
  const std::string straight_dir = fresh_dir("recipe-straight"), split_dir = fresh_dir("recipe-split");
  Trainer straight(data, full_recipe(data, 8), straight_dir, torch::kCPU);
  ASSERT_TRUE(straight.has_ema());
  straight.start();
  ASSERT_EQ(straight.run().status, TrainResult::Status::Finished);
  {
    Trainer first(data, full_recipe(data, 4), split_dir, torch::kCPU);
    first.start();
    first.run();
  }
  Trainer second(data, full_recipe(data, 8), split_dir, torch::kCPU);
  second.resume();
  ASSERT_EQ(second.run().status, TrainResult::Status::Finished);
  for (const auto& p : straight.denoiser().named_parameters())
    EXPECT_TRUE(p.value().equal(second.denoiser().named_parameters()[p.key()])) << p.key();
  // The shipped model is the moving average: equal in both runs, and not the live weights.
  const MotionModel a = MotionModel::load(straight_dir, torch::kCPU), b = MotionModel::load(split_dir, torch::kCPU);
  bool any_differs_from_live = false;
  for (const auto& p : a.denoiser->named_parameters()) {
    EXPECT_TRUE(p.value().equal(b.denoiser->named_parameters()[p.key()])) << p.key();
    any_differs_from_live = any_differs_from_live || !p.value().equal(straight.denoiser().named_parameters()[p.key()]);
  }
  EXPECT_TRUE(any_differs_from_live);
  EXPECT_EQ(a.provenance.value("weights", ""), "ema");
  // The learning rate logged is the scheduled one; validation every 2 steps, each step once.
  const auto log = read_loss_log(split_dir + "/loss.csv", 100);
  ASSERT_EQ(log.size(), 8u);
  EXPECT_NEAR(log[0].lr, full_recipe(data, 8).train.lr_at(1), 1e-5 * log[0].lr);  // csv: 6 digits
  const auto val = parse_validation_csv(read_file(split_dir + "/val.csv"), 100);
  ASSERT_EQ(val.size(), 4u);
  const auto val_straight = parse_validation_csv(read_file(straight_dir + "/val.csv"), 100);
  for (size_t i = 0; i < val.size(); ++i) {
    EXPECT_EQ(val[i].step, int64_t(2 * (i + 1)));
    EXPECT_NEAR(val[i].x0_mse, val_straight[i].x0_mse, 1e-5);  // csv keeps 6 digits
    EXPECT_GT(val[i].joint_error, 0);
    EXPECT_EQ(val[i].x0_mse_per_level.size(), 5u);
  }
  EXPECT_TRUE(file_exists(split_dir + "/val.png"));
  fs::remove_all(straight_dir);
  fs::remove_all(split_dir);
}

// A branch that changes the parameterisation restarts the average: after restart_ema() the saved
// model is the live weights, and training on averages from there.
TEST(Recipe, RestartedMovingAverageStartsFromTheLiveWeights) {
  const Dataset data = with_validation_pairs();
  const std::string dir = fresh_dir("recipe-restart-ema");
  {
    Trainer first(data, full_recipe(data, 4), dir, torch::kCPU);
    first.start();
    first.run();
  }
  Trainer second(data, full_recipe(data, 4), dir, torch::kCPU);
  second.resume();
  {
    const MotionModel averaged = MotionModel::load(dir, torch::kCPU);
    bool differs = false;
    for (const auto& p : averaged.denoiser->named_parameters())
      differs = differs || !p.value().equal(second.denoiser().named_parameters()[p.key()]);
    ASSERT_TRUE(differs);  // else the test below could not fail
  }
  second.restart_ema();
  second.save_model();
  const MotionModel restarted = MotionModel::load(dir, torch::kCPU);
  for (const auto& p : restarted.denoiser->named_parameters())
    EXPECT_TRUE(p.value().equal(second.denoiser().named_parameters()[p.key()])) << p.key();
  fs::remove_all(dir);

  RunConfig plain = full_recipe(data, 2);
  plain.train.ema_decay = 0;
  const std::string plain_dir = fresh_dir("recipe-no-ema");
  Trainer no_average(data, plain, plain_dir, torch::kCPU);
  no_average.start();
  EXPECT_THROW(no_average.restart_ema(), Error);
  fs::remove_all(plain_dir);
}

// freeze_trained: a branch trains only the weights it switched on (here the correction net); the
// rest is frozen at the stored run's moving average, the network that run samples with, so the
// branch's model is the stored model plus a correction. A new run or a branch without new weights
// is refused.
TEST(Recipe, FreezeTrainedTrainsOnlyTheBranchOnTheMovingAverage) {
  const Dataset data = with_validation_pairs();
  const std::string dir = fresh_dir("recipe-freeze");
  {
    Trainer first(data, full_recipe(data, 4), dir, torch::kCPU);
    first.start();
    first.run();
  }
  const MotionModel stored = MotionModel::load(dir, torch::kCPU);  // the moving average
  {
    Trainer unfrozen(data, full_recipe(data, 4), dir, torch::kCPU);
    unfrozen.resume();
    bool differs = false;
    for (const auto& p : stored.denoiser->named_parameters())
      differs = differs || !p.value().equal(unfrozen.denoiser().named_parameters()[p.key()]);
    ASSERT_TRUE(differs);  // the live weights are not the average, so the checks below can fail
  }
  RunConfig branch = full_recipe(data, 8);
  branch.denoiser.correction_net_width = 8;
  branch.train.freeze_trained = true;
  Trainer second(data, branch, dir, torch::kCPU);
  for (const auto& [name, p] : second.optimizer().params())
    EXPECT_EQ(name.rfind("denoiser.correction_net.", 0), 0u) << name << " should be frozen";
  second.resume();
  ASSERT_EQ(second.run().status, TrainResult::Status::Finished);
  const MotionModel branched = MotionModel::load(dir, torch::kCPU);
  auto live = second.denoiser().named_parameters();
  auto saved = branched.denoiser->named_parameters();
  for (const auto& p : stored.denoiser->named_parameters()) {
    EXPECT_TRUE(p.value().equal(live[p.key()])) << p.key() << ": the live weight moved";
    EXPECT_TRUE(p.value().equal(saved[p.key()])) << p.key() << ": the saved weight moved";
  }
  auto saved_text = branched.text_module->named_parameters();
  for (const auto& p : stored.text_module->named_parameters())
    EXPECT_TRUE(p.value().equal(saved_text[p.key()])) << p.key();
  EXPECT_GT(saved["correction_net.conv_out.weight"].abs().max().item<double>(), 0.0);
  EXPECT_FALSE(second.denoiser().is_training());  // frozen at what samples: no dropout
  fs::remove_all(dir);

  const std::string new_dir = fresh_dir("recipe-freeze-new");
  Trainer fresh(data, branch, new_dir, torch::kCPU);
  EXPECT_THROW(fresh.start(), Error);
  RunConfig nothing_to_train = full_recipe(data, 8);
  nothing_to_train.train.freeze_trained = true;
  EXPECT_THROW(Trainer(data, nothing_to_train, new_dir, torch::kCPU), Error);
  fs::remove_all(new_dir);
}

TEST(Recipe, HistoryAugmentationDrawsOtherPairsAndDropsSome) {
  TrainRng rng(3);
  int swapped = 0, dropped = 0, total = 0;
  for (int k = 0; k < 50; ++k) {
    const StepDraws d = draw_step(rng, 8, 8, 1000, 0.1, 0.3, 0.2);
    ASSERT_TRUE(d.past_source.defined());
    for (int64_t i = 0; i < 8; ++i) {
      swapped += d.past_source[i].item<int64_t>() != i;
      dropped += !d.has_past[i].item<bool>();
      ++total;
    }
  }
  EXPECT_NEAR(double(swapped) / total, 0.3, 0.06);
  EXPECT_NEAR(double(dropped) / total, 0.2, 0.06);
  TrainRng plain(3);
  EXPECT_FALSE(draw_step(plain, 8, 8, 1000, 0.1).past_source.defined());  // off: nothing more drawn
}

// The torch forward kinematics of features against the plain C++ one (motion/motion.h).
TEST(GeometricLoss, FeatureKinematicsMatchesForwardKinematics) {
  const Dataset data = synthetic_dataset(2, 1);
  const Sample& s = data.pairs[0];
  const int D = data.dim, T = s.n_frames();
  Features f;
  f.n_frames = T, f.dim = D, f.values.assign(s.features.begin(), s.features.end());
  Skeleton sk = data.skeleton;
  const Motion m = features_to_motion(sk, f, data.fps);
  const std::vector<Vec3> expected = forward_kinematics(sk, m);
  std::vector<float> normalised(s.features.begin(), s.features.end());
  data.normalise(normalised.data(), T);
  FeatureKinematics fk(data.skeleton, data.mean, data.std, data.fps, torch::kCPU);
  const torch::Tensor p = fk.joint_positions(torch::tensor(normalised).view({1, T, D}));
  ASSERT_EQ(p.size(2), sk.n_joints());
  for (int t = 0; t < T; ++t)
    for (int j = 0; j < sk.n_joints(); ++j)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(p[0][t][j][c].item<double>(),
                    expected[size_t(t) * sk.n_joints() + j][size_t(c)] * sk.metres_per_unit, 1e-4)
            << "frame " << t << " joint " << j;
}

TEST(GeometricLoss, ZeroForThePerfectPredictionAndLargeForAFlicker) {
  const Dataset data = synthetic_dataset(2, 1);
  const int D = data.dim;
  const Sample& s = data.clips[0];
  const int T = s.n_frames();
  std::vector<float> normalised(s.features.begin(), s.features.end());
  data.normalise(normalised.data(), T);
  const torch::Tensor x0 = torch::tensor(normalised).view({1, T, D});
  const torch::Tensor mask = torch::ones({1, T}, torch::kBool);
  FeatureKinematics fk(data.skeleton, data.mean, data.std, data.fps, torch::kCPU);
  const GeometricWeights w{1, 1, 1};
  const GeometricTerms same = geometric_loss(fk, x0, x0, mask, w);
  EXPECT_NEAR(same.total.item<double>(), 0.0, 1e-10);
  // A period-2 flicker of the joint rotations moves positions a little and velocities a lot.
  const torch::Tensor sign = torch::arange(T).remainder(2).mul(2).sub(1).to(torch::kFloat32).view({1, T, 1});
  torch::Tensor flicker = x0.clone();
  flicker.narrow(2, 3, D - 3).add_(0.3 * sign);
  const GeometricTerms bad = geometric_loss(fk, flicker, x0, mask, w);
  EXPECT_GT(bad.velocity.item<double>(), 0.0);
  EXPECT_GT(bad.position.item<double>(), 0.0);
  // A padded frame changes nothing.
  const torch::Tensor padded = torch::cat({flicker, torch::full({1, 2, D}, 1e3)}, 1);
  const torch::Tensor padded_x0 = torch::cat({x0, torch::zeros({1, 2, D})}, 1);
  const torch::Tensor padded_mask = torch::cat({mask, torch::zeros({1, 2}, torch::kBool)}, 1);
  EXPECT_NEAR(geometric_loss(fk, padded, padded_x0, padded_mask, w).velocity.item<double>(),
              bad.velocity.item<double>(), 1e-6);
}

}  // namespace
}  // namespace pcmdm
