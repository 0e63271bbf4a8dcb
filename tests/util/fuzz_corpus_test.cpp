// Every libFuzzer target has a committed seed corpus and is in scripts/fuzz.sh's list: the script
// refuses to start without fuzz/corpus/<target>/, and a seed can be lost to .gitignore (*.pcd hid
// the dataset_file target's).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace pcmdm {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> matches(const std::string& text, const std::regex& pattern) {
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it)
    out.insert((*it)[1].str());
  return out;
}

TEST(FuzzCorpus, EveryTargetHasCommittedSeedsAndIsRunByTheScript) {
  const fs::path root = PCMDM_SOURCE_DIR;
  const std::set<std::string> targets =
      matches(read_text(root / "fuzz/CMakeLists.txt"), std::regex(R"(pcmdm_fuzz_target\((\w+))"));
  ASSERT_GE(targets.size(), 12u);

  std::smatch all;
  const std::string script = read_text(root / "scripts/fuzz.sh");
  ASSERT_TRUE(std::regex_search(script, all, std::regex(R"(\nall=\(([^)]*)\))")));
  const std::string listed = all[1].str();
  const std::set<std::string> in_script = matches(listed, std::regex(R"((\w+))"));
  EXPECT_EQ(in_script, targets);

  for (const std::string& t : targets) {
    const fs::path corpus = root / "fuzz/corpus" / t;
    ASSERT_TRUE(fs::is_directory(corpus)) << corpus;
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(corpus)) files += e.is_regular_file() ? 1 : 0;
    EXPECT_GT(files, 0u) << corpus;
  }
}

}  // namespace
}  // namespace pcmdm
