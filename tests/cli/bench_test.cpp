// `pcmdm bench` runs every section and counts the network calls each sampler makes: at 2 steps
// on 3 windows with CFG, the reference loop makes 2 x 3 x 2 = 12 calls, one call per window (both
// CFG branches together) 6, and the batched sampler 4 (the first step runs the windows in turn so
// that each has its predecessor's prediction as its past, docs/SAMPLERS.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "test_support.h"

namespace pcmdm {
namespace {

TEST(Bench, QuickRunPrintsEverySectionWithTheCallCountsOfEachSampler) {
  const std::string model = std::string(PCMDM_SOURCE_DIR) + "/models/default";
  const bool has_model = std::filesystem::exists(model + "/model.json");
  const std::string printed =
      testing::run_command(std::string(PCMDM_BINARY_DIR) + "/pcmdm bench --quick --steps 2 --model '" +
                           (has_model ? model : "") + "' 2>&1; echo rc=$?");
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;
  for (const char* line : {"| reference loop: a call per window and CFG branch, text tower in every call | 12 | ",
                           "| + each prompt encoded once | 12 | ", "| + both CFG branches in one call | 6 | ",
                           "| + all windows in one call per step (the batched sampler) | 4 | "})
    EXPECT_NE(printed.find(line), std::string::npos) << "missing: " << line << "\n" << printed;
  // Standard workload rows: | model | steps | s | real-time factor | MiB | calls 4 | s | calls 12 | speed-up |
  for (const char* model : {"paper 256/8", "authors 512/8"}) {
    const std::regex row(std::string("\\| ") + model +
                         R"( \| 2 \| [0-9.]+ \| [0-9.]+ \| [0-9]+ \| 4 \| [0-9.]+ \| 12 \| [0-9.]+x \|)");
    EXPECT_TRUE(std::regex_search(printed, row)) << model << "\n" << printed;
  }
  if (has_model) {
    EXPECT_NE(printed.find("`pcmdm serve` session"), std::string::npos) << printed;
    EXPECT_NE(printed.find("| 3 | bow | 2 | "), std::string::npos) << printed;
    // One 60 s prompt: 20 windows of the shipped model's 90 frames.
    EXPECT_TRUE(std::regex_search(printed, std::regex(R"(\| 60 \| 20 \| [0-9.]+ \| [0-9.]+ \| [0-9]+ \| [0-9]+ \|)")))
        << printed;
  }
}

}  // namespace
}  // namespace pcmdm
