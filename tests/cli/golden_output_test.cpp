// No output changes by a single byte for the same seed: `pcmdm generate` on the shipped model,
// one fixed stream, each sampler, one thread, must write the joints.npy and motion.bvh pinned in
// tests/cli/golden/pins.txt (scripts/pin-golden.sh records them). Refactors keep these bytes; a
// change that is meant to move them (a new shipped model) re-pins and says why.
//
// Bytes are only comparable on the CPU they were pinned on: OpenBLAS picks its kernels by CPU, and
// other kernels round differently. On another CPU the test compares joints.npy numerically with
// the pinned copy instead (1 mm), and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/npy.h"
#include "test_support.h"

namespace pcmdm {
namespace {

struct Pins {
  std::string cpu;
  std::map<std::string, std::string> sha;  // "<sampler> <file>" -> hex
};

Pins read_pins(const std::string& path) {
  Pins p;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("cpu ", 0) == 0) {
      p.cpu = line.substr(4);
      continue;
    }
    std::istringstream words(line);
    std::string sampler, file, hex;
    words >> sampler >> file >> hex;
    p.sha[sampler + " " + file] = hex;
  }
  return p;
}

std::string this_cpu() {
  const std::string name = testing::run_command("grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'");
  const std::string flags = testing::run_command(
      "grep -m1 '^flags' /proc/cpuinfo | tr ' ' '\\n' | grep -E '^(avx|avx2|fma|avx512f)$' | sort | "
      "tr '\\n' ' ' | sed 's/ $//'");
  auto trim = [](std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  };
  return trim(name) + " | " + trim(flags);
}

std::string sha256(const std::string& path) {
  const std::string printed = testing::run_command("sha256sum '" + path + "'");
  return printed.substr(0, printed.find(' '));
}

class GoldenOutput : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenOutput, GenerateWritesThePinnedBytes) {
  const std::string sampler = GetParam();
  const std::string source = PCMDM_SOURCE_DIR, model = source + "/models/default";
  if (!std::filesystem::exists(model + "/model.json")) GTEST_SKIP() << "no shipped model in " << model;
  const Pins pins = read_pins(source + "/tests/cli/golden/pins.txt");
  ASSERT_EQ(pins.sha.count(sampler + " joints.npy"), 1u) << "no pin for " << sampler;

  const std::string out = testing::make_temp_dir("golden_" + sampler);
  const std::string printed =
      testing::run_command("PCMDM_THREADS=1 " + std::string(PCMDM_BINARY_DIR) + "/pcmdm generate --model '" + model +
                           "' --prompt 'walk forward:2' --prompt 'wave right hand:1.5' --prompt 'bow:2' --sampler " +
                           sampler + " --steps 8 --seed 11 --quiet --out '" + out + "' 2>&1; echo rc=$?");
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;

  if (this_cpu() == pins.cpu) {
    for (const char* file : {"joints.npy", "motion.bvh"})
      EXPECT_EQ(sha256(out + "/" + file), pins.sha.at(sampler + " " + file))
          << sampler << " " << file << " changed (scripts/pin-golden.sh re-pins a deliberate change)";
  } else {
    std::cout << "[ golden   ] pinned on '" << pins.cpu << "', running on '" << this_cpu()
              << "': comparing joints.npy within 1 mm instead of byte for byte\n";
    const std::vector<float> got = read_npy(out + "/joints.npy").as_float();
    const std::vector<float> want = read_npy(source + "/tests/cli/golden/" + sampler + "-joints.npy").as_float();
    ASSERT_EQ(got.size(), want.size());
    double worst = 0;
    for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, double(std::fabs(got[i] - want[i])));
    EXPECT_LT(worst, 1e-3) << sampler << ": joints moved by up to " << worst << " m";
  }
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(EverySampler, GoldenOutput,
                         ::testing::Values("independent", "autoregressive", "inpainting", "compositional"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pcmdm
