// DenoiserConfig: JSON round trip, validation, and the shipped configs/*.json.
#include <gtest/gtest.h>

#include <fstream>

#include "model/denoiser.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

void expect_bad_input(const nlohmann::json& j, const std::string& needle) {
  try {
    DenoiserConfig::from_json(j);
    ADD_FAILURE() << "accepted " << j.dump();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput) << j.dump();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(DenoiserConfig, RoundTripsThroughJson) {
  DenoiserConfig c;
  c.feature_dim = 45;
  c.latent_dim = 96;
  c.num_heads = 3;
  c.ff_dim = 200;
  c.num_layers = 3;
  c.dropout = 0.25;
  c.past_frames = 0;
  c.text_dim = 64;
  c.max_frames = 120;
  const DenoiserConfig back = DenoiserConfig::from_json(c.to_json());
  EXPECT_EQ(back.to_json(), c.to_json());
  EXPECT_EQ(back.num_heads, 3);
  EXPECT_EQ(back.past_frames, 0);
  EXPECT_DOUBLE_EQ(back.dropout, 0.25);
}

TEST(DenoiserConfig, MissingKeysKeepDefaultsAndCommentsAreSkipped) {
  const DenoiserConfig c = DenoiserConfig::from_json({{"_comment", "tiny"}, {"latent_dim", 64}});
  EXPECT_EQ(c.latent_dim, 64);
  EXPECT_EQ(c.num_heads, DenoiserConfig().num_heads);
  EXPECT_EQ(c.feature_dim, DenoiserConfig().feature_dim);
}

TEST(DenoiserConfig, RejectsNonsenseSizes) {
  expect_bad_input({{"latent_dim", 250}, {"num_heads", 4}}, "does not divide");
  expect_bad_input({{"latent_dim", 63}, {"num_heads", 1}}, "even");
  expect_bad_input({{"latent_dim", 0}}, "latent_dim");
  expect_bad_input({{"num_layers", -2}}, "num_layers");
  expect_bad_input({{"feature_dim", 0}}, "feature_dim");
  expect_bad_input({{"past_frames", -1}}, "past_frames");
  expect_bad_input({{"dropout", 1.0}}, "dropout");
  expect_bad_input({{"max_frames", 0}}, "max_frames");
  expect_bad_input({{"latent_dim", 64.5}}, "integer");
  expect_bad_input({{"ff_dim", "1024"}}, "integer");
  expect_bad_input({{"latent", 256}}, "unknown key \"latent\"");
  expect_bad_input(nlohmann::json::array({1, 2}), "object");
}

TEST(DenoiserConfig, FileErrorsNameTheFile) {
  const std::string dir = testing::make_temp_dir("config");
  const std::string bad = dir + "/bad.json";
  std::ofstream(bad) << "{\"latent_dim\": 64,";
  for (const std::string& path : {bad, dir + "/missing.json"}) {
    try {
      DenoiserConfig::from_file(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
    }
  }
}

TEST(DenoiserConfig, ShippedConfigsLoadAndPaperMatchesTable4) {
  const std::string dir = std::string(PCMDM_SOURCE_DIR) + "/configs/";
  for (const char* name : {"tiny", "small", "medium", "paper", "authors"})
    EXPECT_NO_THROW(DenoiserConfig::from_file(dir + name + ".json")) << name;
  EXPECT_NO_THROW(Denoiser(DenoiserConfig::from_file(dir + "tiny.json")));
  const DenoiserConfig paper = DenoiserConfig::from_file(dir + "paper.json");
  EXPECT_EQ(paper.latent_dim, 256);
  EXPECT_EQ(paper.num_heads, 4);
  EXPECT_EQ(paper.ff_dim, 1024);
  EXPECT_EQ(paper.num_layers, 8);
  EXPECT_DOUBLE_EQ(paper.dropout, 0.1);
  EXPECT_EQ(paper.past_frames, 5);
  EXPECT_EQ(DenoiserConfig::from_file(dir + "authors.json").latent_dim, 512);
}

}  // namespace
}  // namespace pcmdm
