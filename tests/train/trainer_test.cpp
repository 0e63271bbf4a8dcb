#include "train/trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include "model/motion_model.h"
#include "test_support.h"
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

RunConfig config_for(const Dataset& data, int64_t steps, int64_t save_every, double dropout = 0.1) {
  RunConfig c = tiny_run_config(dropout);
  c.train.steps = steps;
  c.train.save_every = save_every;
  c.train.seed = 17;
  return make_run_config(data, c, "synthetic.pcd");
}

// Every parameter and buffer, by name.
std::map<std::string, torch::Tensor> weights(Trainer& t) {
  std::map<std::string, torch::Tensor> w;
  for (const auto& p : t.denoiser().named_parameters()) w["d." + p.key()] = p.value().detach().clone();
  for (const auto& p : t.text_encoder().named_parameters()) w["t." + p.key()] = p.value().detach().clone();
  return w;
}

TEST(Trainer, ResumedRunEndsBitIdenticalToAnUninterruptedOne) {
  const Dataset data = synthetic_dataset(3, 2);
  const std::string straight_dir = fresh_dir("straight"), split_dir = fresh_dir("split");
  Trainer straight(data, config_for(data, 8, 100), straight_dir, torch::kCPU);
  straight.start();
  ASSERT_EQ(straight.run().status, TrainResult::Status::Finished);

  {  // 4 steps, stop (the end of a shorter run saves a checkpoint) ...
    Trainer first(data, config_for(data, 4, 100), split_dir, torch::kCPU);
    first.start();
    first.run();
  }
  Trainer second(data, config_for(data, 8, 100), split_dir, torch::kCPU);  // ... a fresh process
  second.resume();
  EXPECT_EQ(second.step(), 4);
  ASSERT_EQ(second.run().status, TrainResult::Status::Finished);

  const auto a = weights(straight), b = weights(second);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, w] : a) EXPECT_TRUE(w.equal(b.at(name))) << name << " differs";
  // The optimiser state too, and the loss log holds each step once.
  for (const auto& [name, s] : straight.optimizer().state()) {
    EXPECT_EQ(s.step, second.optimizer().state().at(name).step) << name;
    EXPECT_TRUE(s.exp_avg_sq.equal(second.optimizer().state().at(name).exp_avg_sq)) << name;
  }
  EXPECT_EQ(read_file(straight_dir + "/loss.csv").size() > 0, true);
  const auto log_a = read_loss_log(straight_dir + "/loss.csv", 100),
             log_b = read_loss_log(split_dir + "/loss.csv", 100);
  ASSERT_EQ(log_a.size(), 8u);
  ASSERT_EQ(log_b.size(), 8u);
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(log_a[i].loss, log_b[i].loss) << "step " << i + 1;
  fs::remove_all(straight_dir);
  fs::remove_all(split_dir);
}

TEST(Trainer, KeepsTheNewestTwoCheckpointsAndAModelThatLoads) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir("keep");
  Trainer t(data, config_for(data, 6, 2), dir, torch::kCPU);
  t.start();
  t.run();
  const auto ckpts = list_checkpoints(dir);
  ASSERT_EQ(ckpts.size(), 2u);
  EXPECT_EQ(ckpts[0], checkpoint_path(dir, 6));
  EXPECT_EQ(ckpts[1], checkpoint_path(dir, 4));
  EXPECT_TRUE(file_exists(dir + "/loss.png"));
  EXPECT_TRUE(file_exists(dir + "/run.json"));

  // The model folder is the trained network: same prediction as the trainer's own modules.
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  EXPECT_EQ(model.provenance.at("step"), 6);
  t.denoiser().eval();
  t.text_encoder().eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, 20, data.dim}), ts = torch::tensor({500}, torch::kInt64);
  const torch::Tensor emb = t.text_encoder().encode({"move left"});
  EXPECT_TRUE(torch::allclose(model.denoiser->forward(x, ts, model.text_encoder->encode({"move left"})),
                              t.denoiser().forward(x, ts, emb)));
  fs::remove_all(dir);
}

// A committed resume state holds only the checkpoint: resuming it with no steps left must still
// write the model folder that `generate` and `eval` read, with the checkpoint's step.
TEST(Trainer, ResumingWithNoStepsLeftWritesTheCheckpointsModel) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir("export");
  {
    Trainer t(data, config_for(data, 4, 2), dir, torch::kCPU);
    t.start();
    t.run();
  }
  fs::remove(dir + "/model.json");
  fs::remove(dir + "/model.safetensors");
  Trainer again(data, config_for(data, 4, 2), dir, torch::kCPU);
  again.resume();
  ASSERT_EQ(again.run().status, TrainResult::Status::Finished);
  EXPECT_EQ(again.step(), 4);
  EXPECT_EQ(list_checkpoints(dir).size(), 2u);
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  EXPECT_EQ(model.provenance.at("step"), 4);
  fs::remove_all(dir);
}

// Runs 4 steps saving every 2, damages the newest checkpoint with `damage`, and resumes.
void expect_fallback_to_step_2(const std::string& tag, const std::function<void(const std::string&)>& damage,
                               const std::string& expected_message) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir(tag);
  {
    Trainer t(data, config_for(data, 4, 2), dir, torch::kCPU);
    t.start();
    t.run();
  }
  damage(checkpoint_path(dir, 4));
  EXPECT_ANY_THROW(read_checkpoint(checkpoint_path(dir, 4)));
  Trainer resumed(data, config_for(data, 4, 2), dir, torch::kCPU);
  std::vector<std::string> messages;
  resumed.resume([&](const std::string& m) { messages.push_back(m); });
  EXPECT_EQ(resumed.step(), 2);
  ASSERT_GE(messages.size(), 1u);
  EXPECT_NE(messages[0].find(expected_message), std::string::npos) << messages[0];
  EXPECT_EQ(read_loss_log(dir + "/loss.csv", 100).size(), 2u);  // steps 3-4 will be redone
  fs::remove_all(dir);
}

TEST(Trainer, CorruptedCheckpointIsRefusedAndThePreviousOneUsed) {
  expect_fallback_to_step_2(
      "corrupt",
      [](const std::string& path) {
        std::string bytes = read_file(path);
        bytes[bytes.size() - 10] ^= 0x40;  // one bit of the tensor data
        std::ofstream(path, std::ios::binary) << bytes;
      },
      "checksum mismatch");
}

TEST(Trainer, TruncatedCheckpointIsRefusedAndThePreviousOneUsed) {
  expect_fallback_to_step_2(
      "truncated", [](const std::string& path) { fs::resize_file(path, fs::file_size(path) / 2); }, "truncated");
}

TEST(Trainer, NoUsableCheckpointIsAClearError) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir("none");
  Trainer t(data, config_for(data, 4, 2), dir, torch::kCPU);
  EXPECT_THROW(t.resume(), Error);
  t.start();
  Trainer again(data, config_for(data, 4, 2), dir, torch::kCPU);
  try {
    again.start();
    FAIL() << "a second run in the same folder must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a training run"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Trainer, NonFiniteLossStopsWithAMessageAndKeepsTheLastGoodCheckpoint) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir("nan");
  Trainer t(data, config_for(data, 10, 2), dir, torch::kCPU);
  t.start();
  TrainCallbacks callbacks;
  callbacks.transform_loss = [](const torch::Tensor& loss, int64_t step) {
    return step == 5 ? loss * std::numeric_limits<float>::quiet_NaN() : loss;
  };
  const TrainResult r = t.run(callbacks);
  EXPECT_EQ(r.status, TrainResult::Status::NonFinite);
  EXPECT_EQ(r.step, 4);
  EXPECT_NE(r.message.find("loss is NaN at step 5"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("last good checkpoint (step 4)"), std::string::npos) << r.message;
  EXPECT_EQ(list_checkpoints(dir).front(), checkpoint_path(dir, 4));
  EXPECT_NO_THROW(read_checkpoint(checkpoint_path(dir, 4)));
  fs::remove_all(dir);
}

TEST(Trainer, StopRequestSavesACheckpointAndStops) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir("stop");
  Trainer t(data, config_for(data, 100, 50), dir, torch::kCPU);
  t.start();
  int steps = 0;
  TrainCallbacks callbacks;
  callbacks.on_step = [&](const LossRecord&, double) { ++steps; };
  callbacks.stop_requested = [&] { return steps == 3; };
  const TrainResult r = t.run(callbacks);
  EXPECT_EQ(r.status, TrainResult::Status::Interrupted);
  EXPECT_EQ(r.step, 3);
  EXPECT_EQ(list_checkpoints(dir).front(), checkpoint_path(dir, 3));
  fs::remove_all(dir);
}

TEST(Trainer, ResumingWithDifferentSettingsIsRefused) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::string dir = fresh_dir("conflict");
  {
    Trainer t(data, config_for(data, 2, 2), dir, torch::kCPU);
    t.start();
    t.run();
  }
  RunConfig other = config_for(data, 4, 2);
  other.train.lr = 0.5;
  Trainer t(data, other, dir, torch::kCPU);
  try {
    t.resume();
    FAIL() << "expected a conflict";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("training option \"lr\" differs"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A branch that switches time_film, the learned filter or the correction net on starts from the trained network (the
// new weights at zero, the rest as stored) and trains them; switching it off again would drop them
// and is refused.
TEST(Trainer, BranchAddsSwitchedOnAtResumeStartFromTheTrainedNetwork) {
  const Dataset data = synthetic_dataset(2, 2);
  const std::vector<std::pair<std::string, std::function<void(DenoiserConfig&)>>> branches = {
      {"time_film", [](DenoiserConfig& c) { c.time_film = true; }},
      {"learned_filter", [](DenoiserConfig& c) { c.learned_filter_taps = 3; }},
      {"learned_filter_time",
       [](DenoiserConfig& c) {
         c.learned_filter_taps = 3;
         c.learned_filter_time_basis = true;
       }},
      {"correction_net.conv_out", [](DenoiserConfig& c) { c.correction_net_width = 8; }}};
  for (const auto& [module, switch_on] : branches) {
    SCOPED_TRACE(module);
    const std::string dir = fresh_dir(module);
    std::map<std::string, torch::Tensor> trained;
    {
      Trainer t(data, config_for(data, 2, 2), dir, torch::kCPU);
      t.start();
      t.run();
      trained = weights(t);
    }
    RunConfig branch = config_for(data, 4, 2);
    switch_on(branch.denoiser);
    const std::string added = "d." + module + ".weight";
    {
      Trainer t(data, branch, dir, torch::kCPU);
      t.resume();
      EXPECT_EQ(t.step(), 2);
      const auto resumed = weights(t);
      for (const auto& [name, w] : trained) EXPECT_TRUE(w.equal(resumed.at(name))) << name << " differs";
      ASSERT_TRUE(resumed.count(added));
      EXPECT_EQ(resumed.at(added).abs().max().item<double>(), 0.0);
      ASSERT_EQ(t.run().status, TrainResult::Status::Finished);
      EXPECT_GT(weights(t).at(added).abs().max().item<double>(), 0.0);
    }
    Trainer back(data, config_for(data, 6, 2), dir, torch::kCPU);
    EXPECT_THROW(back.resume(), Error);
    fs::remove_all(dir);
  }
}

// std_floor: the run normalises with max(std, floor), saves that std with the model, and a resume
// may not change it.
TEST(Trainer, StdFloorNormalisesWithTheFlooredStdAndSavesIt) {
  const Dataset data = synthetic_dataset(2, 2);
  std::vector<float> sorted = data.std;
  std::sort(sorted.begin(), sorted.end());
  const double floor = sorted[sorted.size() / 2];  // lifts about half of the features
  ASSERT_LT(sorted.front(), floor);
  const std::string dir = fresh_dir("floor");
  RunConfig c = config_for(data, 2, 2);
  c.train.std_floor = floor;
  {
    Trainer t(data, c, dir, torch::kCPU);
    t.start();
    ASSERT_EQ(t.run().status, TrainResult::Status::Finished);
  }
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  ASSERT_EQ(model.std.size(), data.std.size());
  for (size_t d = 0; d < data.std.size(); ++d) EXPECT_FLOAT_EQ(model.std[d], std::max(data.std[d], float(floor))) << d;
  RunConfig other = config_for(data, 4, 2);  // the same run without the floor
  Trainer t(data, other, dir, torch::kCPU);
  EXPECT_THROW(t.resume(), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
