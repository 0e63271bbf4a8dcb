// The MotionCLIP evaluator: it learns to retrieve, saves and loads exactly, refuses corrupt files,
// and resumes to the same state as an uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "eval/evaluator_training.h"
#include "eval/motion_clip.h"
#include "synthetic_data.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

EvaluatorTrainingOptions tiny_options(int steps) {
  EvaluatorTrainingOptions o;
  o.config.latent_dim = 64, o.config.num_heads = 4, o.config.ff_dim = 128, o.config.num_layers = 2;
  o.config.embed_dim = 64, o.config.dropout = 0.0;
  o.config.text.word_dim = 32, o.config.text.num_layers = 1, o.config.text.num_heads = 2, o.config.text.ff_dim = 64;
  o.config.text.dropout = 0.0;
  o.steps = steps, o.batch = 32, o.lr = 1e-3, o.checkpoint_every = 1000, o.seed = 3;
  return o;
}

TEST(MotionClip, EmbeddingsAreUnitVectorsAndIgnorePadding) {
  const Dataset d = testing::synthetic_dataset(1, 1, 0, 0);
  MotionClipEvaluator ev = new_evaluator(d, tiny_options(1).config, 0);
  ev.net->eval();
  torch::NoGradGuard g;
  torch::Tensor x = torch::randn({1, 20, d.dim});
  torch::Tensor padded = torch::cat({x, 100 * torch::randn({1, 7, d.dim})}, 1);
  torch::Tensor mask = torch::ones({1, 27}, torch::kBool);
  mask.slice(1, 20, 27).fill_(false);
  const torch::Tensor a = ev.net->encode_motion(x, torch::ones({1, 20}, torch::kBool));
  const torch::Tensor b = ev.net->encode_motion(padded, mask);
  EXPECT_NEAR(a.norm().item<double>(), 1.0, 1e-5);
  EXPECT_LT((a - b).abs().max().item<double>(), 1e-5);
  EXPECT_NEAR(ev.net->encode_text({"jump up quickly"}).norm().item<double>(), 1.0, 1e-5);
}

TEST(MotionClip, ContrastiveLossOfPerfectAlignmentIsLowAndCountsDuplicatesAsPositives) {
  const Dataset d = testing::synthetic_dataset(1, 1, 0, 0);
  MotionClipEvaluator ev = new_evaluator(d, tiny_options(1).config, 0);
  const torch::Tensor e = torch::eye(4);
  // Perfect alignment with temperature 0.1: loss = -log(e^10 / (e^10 + 3)) per direction.
  const double expected = -std::log(std::exp(10.0) / (std::exp(10.0) + 3.0));
  EXPECT_NEAR(ev.net->contrastive_loss(e, e, {"a", "b", "c", "d"}).item<double>(), expected, 1e-5);
  // Rows 0 and 1 share a key: each is a positive of the other (target 1/2 each).
  const torch::Tensor m = torch::tensor({1.0f, 0.0f, 1.0f, 0.0f}).view({2, 2});
  const double both = -std::log(0.5);  // logits equal: softmax 1/2 on each, target 1/2 each
  EXPECT_NEAR(ev.net->contrastive_loss(m, m, {"a", "a"}).item<double>(), both, 1e-6);
}

TEST(MotionClip, TrainedBrieflyRetrievesBetterThanChance) {
  const Dataset d = testing::synthetic_dataset();
  const std::string dir = testing::make_temp_dir("evaluator_train");
  EvaluatorTrainer trainer(d, dir, tiny_options(40), false);
  double first = 0, last = 0;
  while (trainer.steps_done() < trainer.total_steps()) {
    const double l = trainer.step();
    if (trainer.steps_done() <= 5) first += l / 5;
    if (trainer.steps_done() > 35) last += l / 5;
  }
  EXPECT_LT(last, first);
  const nlohmann::json r = evaluate_retrieval(trainer.evaluator(), d, Split::Test);
  // 12 distinct instructions in every pool: chance is 1/12 (top-1) and 3/12 (top-3).
  EXPECT_GT(r["clips"]["top1"].get<double>(), 1.0 / 12 + 0.3) << r.dump();
  EXPECT_GT(r["clips"]["top3"].get<double>(), 3.0 / 12 + 0.4) << r.dump();
  EXPECT_GT(r["pairs"]["top3"].get<double>(), 3.0 / 12 + 0.4) << r.dump();
}

TEST(MotionClip, SavedFolderLoadsToIdenticalEmbeddings) {
  const Dataset d = testing::synthetic_dataset(2, 1, 1, 1);
  const std::string dir = testing::make_temp_dir("evaluator_save");
  EvaluatorTrainer trainer(d, dir, tiny_options(3), false);
  for (int i = 0; i < 3; ++i) trainer.step();
  trainer.save_checkpoint();
  MotionClipEvaluator& a = trainer.evaluator();
  MotionClipEvaluator b = MotionClipEvaluator::load(dir, torch::kCPU);
  const std::vector<std::vector<float>> motions = {d.clips[0].features, d.pairs[0].features};
  EXPECT_TRUE(torch::equal(a.embed_motions(motions), b.embed_motions(motions)));
  EXPECT_TRUE(torch::equal(a.embed_texts({"jump up slowly"}), b.embed_texts({"jump up slowly"})));
  EXPECT_EQ(b.mean, d.mean);
  EXPECT_EQ(b.provenance["steps"], 3);
  EXPECT_TRUE(file_exists(dir + "/loss.tsv"));
}

TEST(MotionClip, CorruptedWeightsAreRefusedByChecksum) {
  const Dataset d = testing::synthetic_dataset(2, 1, 1, 1);
  const std::string dir = testing::make_temp_dir("evaluator_corrupt");
  EvaluatorTrainer trainer(d, dir, tiny_options(1), false);
  trainer.save_checkpoint();
  std::string bytes = read_file(dir + "/evaluator.safetensors");
  bytes[bytes.size() - 5] ^= 0x40;  // a weight byte
  write_file_atomic(dir + "/evaluator.safetensors", bytes);
  try {
    MotionClipEvaluator::load(dir, torch::kCPU);
    FAIL() << "a corrupted evaluator loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
}

TEST(MotionClip, ResumedTrainingEndsWhereAnUninterruptedRunEnds) {
  const Dataset d = testing::synthetic_dataset(2, 1, 1, 1);
  const std::string straight = testing::make_temp_dir("evaluator_straight");
  const std::string resumed = testing::make_temp_dir("evaluator_resumed");
  {
    EvaluatorTrainer t(d, straight, tiny_options(6), false);
    while (t.steps_done() < 6) t.step();
    t.save_checkpoint();
  }
  {
    EvaluatorTrainer t(d, resumed, tiny_options(6), false);
    while (t.steps_done() < 3) t.step();
    t.save_checkpoint();
  }
  EvaluatorTrainer t(d, resumed, tiny_options(6), true);
  EXPECT_EQ(t.steps_done(), 3);
  while (t.steps_done() < 6) t.step();
  t.save_checkpoint();
  MotionClipEvaluator a = MotionClipEvaluator::load(straight, torch::kCPU);
  MotionClipEvaluator b = MotionClipEvaluator::load(resumed, torch::kCPU);
  const std::vector<std::vector<float>> motions = {d.clips[0].features};
  EXPECT_TRUE(torch::allclose(a.embed_motions(motions), b.embed_motions(motions), 1e-6, 1e-6));
  EXPECT_EQ(read_file(straight + "/loss.tsv"), read_file(resumed + "/loss.tsv"));
}

}  // namespace
}  // namespace pcmdm
