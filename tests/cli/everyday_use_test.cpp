// Issue 16 from the command line, on the shipped model: the prompts a new user types first
// generate with their readings printed, "jump" is refused with the short list, a 20 s walk is one
// segment, `pcmdm info` prints the model card and `pcmdm render` draws a real BVH beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/npy.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

std::string shipped_model() { return std::string(PCMDM_SOURCE_DIR) + "/models/default"; }
std::string pcmdm() { return std::string(PCMDM_BINARY_DIR) + "/pcmdm"; }
bool has_wordnet() { return std::filesystem::exists("/usr/share/wordnet/index.verb") || std::getenv("PCMDM_WORDNET"); }

#define REQUIRE_SHIPPED_MODEL_AND_WORDNET()                                                           \
  if (!std::filesystem::exists(shipped_model() + "/model.json")) GTEST_SKIP() << "no models/default"; \
  if (!has_wordnet()) GTEST_SKIP() << "no WordNet (apt-get install wordnet-base)"

TEST(EverydayUse, EverydayPromptsAndALongWalkGenerateWithTheirReadingsPrinted) {
  REQUIRE_SHIPPED_MODEL_AND_WORDNET();
  const std::string out = testing::make_temp_dir("everyday_use");
  const std::string printed =
      testing::run_command(pcmdm() + " generate --model '" + shipped_model() +
                           "' --prompt 'walk:20' --prompt 'stroll:3' --prompt 'jog:2' "
                           "--prompt 'a person walks forward then waves:4' --steps 4 --quiet --out '" +
                           out + "' 2>&1; echo rc=$?");
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;
  for (const char* line :
       {"prompt 2: 'stroll' read as 'walk'", "prompt 3: 'jog' read as 'run'", "prompt 4: 'then' dropped"})
    EXPECT_NE(printed.find(line), std::string::npos) << line << "\n" << printed;
  const auto j = nlohmann::json::parse(read_file(out + "/segments.json"));
  ASSERT_EQ(j["segments"].size(), 4u);
  EXPECT_EQ(j["segments"][0]["n_frames"], 600);
  EXPECT_EQ(j["segments"][0]["windows"], 7);
  EXPECT_EQ(j["segments"][1]["text"], "stroll");
  EXPECT_EQ(j["segments"][1]["read_as"], "walk");
  EXPECT_EQ(read_npy(out + "/joints.npy").shape[0], 600 + 90 + 60 + 120);
  std::filesystem::remove_all(out);
}

TEST(EverydayUse, JumpIsRefusedWithTheActionsAndStylesAndStrictWordsRestoresTheOldRefusal) {
  REQUIRE_SHIPPED_MODEL_AND_WORDNET();
  const std::string out = testing::make_temp_dir("everyday_refused");
  const std::string refused =
      testing::run_command(pcmdm() + " generate --model '" + shipped_model() +
                           "' --prompt 'jump:3' --steps 2 --quiet --out '" + out + "/x' 2>&1; echo rc=$?");
  EXPECT_NE(refused.find("rc=2"), std::string::npos) << refused;
  EXPECT_NE(refused.find("prompt 'jump': the model cannot do 'jump'"), std::string::npos) << refused;
  EXPECT_NE(refused.find("actions: bow, call, dance, dash, gesture, guide, kick, punch, raise"), std::string::npos)
      << refused;
  EXPECT_FALSE(std::filesystem::exists(out + "/x/joints.npy"));
  const std::string strict = testing::run_command(pcmdm() + " generate --model '" + shipped_model() +
                                                  "' --prompt 'stroll:3' --strict-words --steps 2 --quiet --out '" +
                                                  out + "/y' 2>&1; echo rc=$?");
  EXPECT_NE(strict.find("rc=2"), std::string::npos) << strict;
  EXPECT_NE(strict.find("unknown words in prompt 'stroll': stroll"), std::string::npos) << strict;
  std::filesystem::remove_all(out);
}

TEST(EverydayUse, InfoPrintsTheModelCard) {
  REQUIRE_SHIPPED_MODEL_AND_WORDNET();
  const std::string printed =
      testing::run_command(pcmdm() + " info --model '" + shipped_model() + "' 2>&1; echo rc=$?");
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;
  for (const char* line :
       {"architecture: pcmdm denoiser, latent 128, 4 layers, 4 heads, FF 512, past frames 5", "text encoder: built-in",
        "\nactions: bow, call, dance,", "\nstyles: active, angry,",
        "trained segments: 15 to 90 frames (0.50 to 3.00 s)", "\nfps: 30", "skeleton: 21 joints, root Hips",
        "samples pairs, steps ", "data_name bandai", "licence: CC BY-NC 4.0"})
    EXPECT_NE(printed.find(line), std::string::npos) << line << "\n" << printed;
  const auto card =
      nlohmann::json::parse(testing::run_command(pcmdm() + " info --json --model '" + shipped_model() + "'"));
  EXPECT_EQ(card["segments"]["max_frames"], 90);
  EXPECT_GT(card["parameters"]["denoiser"].get<int64_t>(), 100000);
}

TEST(EverydayUse, RenderDrawsARealBvhAndTwoMotionsSideBySide) {
  PCMDM_REQUIRE_SHARED(bvh, "data/bandai/ds2/data/dataset-2_walk_normal_001.bvh");
  const std::string out = testing::make_temp_dir("everyday_render");
  const std::string flags = " --width 300 --gif-size 48 --panels 2 --no-mp4 --out-dir '" + out + "'";
  std::string printed = testing::run_command(pcmdm() + " render '" + bvh + "'" + flags + " 2>&1; echo rc=$?");
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;
  EXPECT_TRUE(std::filesystem::exists(out + "/dataset-2_walk_normal_001.png")) << printed;
  EXPECT_TRUE(std::filesystem::exists(out + "/dataset-2_walk_normal_001.gif")) << printed;
  printed = testing::run_command(pcmdm() + " render '" + bvh + "' '" + bvh + "'" + flags + " 2>&1; echo rc=$?");
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;
  EXPECT_TRUE(std::filesystem::exists(out + "/side_by_side.png")) << printed;
  printed = testing::run_command(pcmdm() + " render '" + bvh + "' a b 2>&1; echo rc=$?");
  EXPECT_EQ(printed.find("rc=0"), std::string::npos) << printed;
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace pcmdm
