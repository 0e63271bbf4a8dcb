#include "text/builtin_text_encoder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

BuiltinTextEncoderConfig small_config() {
  BuiltinTextEncoderConfig c;
  c.word_dim = 32;
  c.num_heads = 4;
  c.ff_dim = 64;
  c.num_layers = 2;
  c.dim = 24;
  c.dropout = 0.1;
  return c;
}

BuiltinTextEncoder small_encoder() {
  torch::manual_seed(7);
  return BuiltinTextEncoder(small_config(),
                            WordTokenizer::build({"walk forward", "wave left hand", "sit down", "jump"}));
}

TEST(BuiltinTextEncoder, EmbedsEachPromptToDim) {
  BuiltinTextEncoder enc = small_encoder();
  enc->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor e = enc->encode({"walk forward", "jump", "wave left hand"});
  EXPECT_EQ(e.sizes(), (std::vector<int64_t>{3, 24}));
  EXPECT_EQ(enc->dim(), 24);
  EXPECT_TRUE(torch::isfinite(e).all().item<bool>());
}

TEST(BuiltinTextEncoder, PaddingInABatchDoesNotChangeAnEmbedding) {
  BuiltinTextEncoder enc = small_encoder();
  enc->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor alone = enc->encode({"jump"});
  const torch::Tensor batched = enc->encode({"wave left hand", "jump"});
  EXPECT_TRUE(torch::allclose(alone[0], batched[1], 1e-5, 1e-5));
}

TEST(BuiltinTextEncoder, WordOrderChangesTheEmbedding) {
  BuiltinTextEncoder enc = small_encoder();
  enc->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor e = enc->encode({"walk forward", "forward walk"});
  EXPECT_GT((e[0] - e[1]).abs().max().item<float>(), 1e-3);
}

TEST(BuiltinTextEncoder, UnknownWordsAreRefusedByEncode) {
  BuiltinTextEncoder enc = small_encoder();
  try {
    enc->encode({"walk", "moonwalk"});
    ADD_FAILURE() << "unknown word accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(std::string(e.what()).rfind("unknown words in prompt 'moonwalk': moonwalk;", 0), 0u) << e.what();
  }
}

TEST(BuiltinTextEncoder, GradientsReachEveryParameterInTrainMode) {
  BuiltinTextEncoder enc = small_encoder();
  enc->train();
  enc->encode({"walk forward", "wave left hand", "sit down", "jump"}).pow(2).sum().backward();
  for (const auto& p : enc->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<float>(), 0.0f) << p.key();
  }
}

TEST(BuiltinTextEncoder, LearnsToSeparatePromptsWithAFewSteps) {
  BuiltinTextEncoder enc = small_encoder();
  enc->train();
  const std::vector<std::string> prompts = {"walk forward", "wave left hand", "sit down", "jump"};
  const torch::Tensor targets = torch::eye(4).repeat({1, 6});  // [4, 24], one pattern per prompt
  torch::optim::Adam opt(enc->parameters(), torch::optim::AdamOptions(3e-3));
  auto loss_now = [&] { return torch::mse_loss(enc->encode(prompts), targets); };
  const float first = loss_now().item<float>();
  for (int step = 0; step < 60; ++step) {
    opt.zero_grad();
    loss_now().backward();
    opt.step();
  }
  enc->eval();
  EXPECT_LT(loss_now().item<float>(), 0.1f * first);
}

TEST(BuiltinTextEncoder, SavedFileLoadsToTheSameEmbeddings) {
  const std::string dir = testing::make_temp_dir("builtin-text");
  BuiltinTextEncoder enc = small_encoder();
  enc->eval();
  save_builtin_text_encoder(*enc, dir + "/text.safetensors");
  BuiltinTextEncoder back = load_builtin_text_encoder(dir + "/text.safetensors");
  back->eval();
  torch::NoGradGuard no_grad;
  EXPECT_EQ(back->config().to_json(), small_config().to_json());
  EXPECT_EQ(back->tokenizer().words(), enc->tokenizer().words());
  EXPECT_TRUE(back->encode({"sit down", "jump"}).equal(enc->encode({"sit down", "jump"})));
  std::filesystem::remove_all(dir);
}

TEST(BuiltinTextEncoder, ConfigRoundTripsAndRefusesBadValues) {
  const BuiltinTextEncoderConfig c = small_config();
  EXPECT_EQ(BuiltinTextEncoderConfig::from_json(c.to_json(), "cfg").to_json(), c.to_json());
  EXPECT_EQ(BuiltinTextEncoderConfig::from_json(nlohmann::json::object(), "cfg").dim, 256);  // defaults
  try {
    BuiltinTextEncoderConfig::from_json({{"word_dim", 30}, {"num_heads", 4}}, "cfg.json");
    ADD_FAILURE() << "bad config accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cfg.json: text encoder \"word_dim\" 30 is not divisible by \"num_heads\" 4");
  }
  EXPECT_THROW(BuiltinTextEncoderConfig::from_json({{"dim", -1}}, "cfg.json"), Error);
  EXPECT_THROW(BuiltinTextEncoderConfig::from_json({{"dropout", 1.5}}, "cfg.json"), Error);
}

}  // namespace
}  // namespace pcmdm
