// The viewer in headless Chromium (tests/browser/viewer_test.mjs, driven by playwright-core)
// against a real server: two prompts, the animation advances, the BVH downloads, a screenshot
// lands in <build>/browser/viewer.png. Skips when chromium, node or playwright-core is missing
// (scripts/setup.sh --with-chromium installs the first two, web/build.sh the last).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "serve_fixture.h"

namespace pcmdm::testing {
namespace {

namespace fs = std::filesystem;

std::string run_and_capture(const std::string& command, int* status) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) {
    *status = -1;
    return "popen failed";
  }
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

TEST(BrowserViewer, AddsTwoPromptsPlaysAndDownloadsTheBvh) {
  const fs::path source = PCMDM_SOURCE_DIR;
  const char* chromium_env = std::getenv("CHROMIUM");
  const std::string chromium = chromium_env ? chromium_env : "/usr/bin/chromium";
  int rc = 0;
  run_and_capture("command -v node", &rc);
  if (rc != 0) GTEST_SKIP() << "node not found (scripts/setup.sh --with-chromium installs it)";
  if (!fs::exists(chromium)) GTEST_SKIP() << chromium << " not found (scripts/setup.sh --with-chromium installs it)";
  if (!fs::exists(source / "web/node_modules/playwright-core/index.mjs"))
    GTEST_SKIP() << "web/node_modules/playwright-core missing (run web/build.sh, which runs npm ci)";
  ASSERT_TRUE(fs::exists(source / "web/dist/index.html")) << "web/dist is not built (web/build.sh)";

  LiveServer server(test_limits(), (source / "web/dist").string());
  const fs::path out = fs::path(PCMDM_BINARY_DIR) / "browser";
  const std::string command = "CHROMIUM='" + chromium + "' node '" +
                              (source / "tests/browser/viewer_test.mjs").string() + "' " + server.url() + " '" +
                              out.string() + "'";
  const std::string output = run_and_capture(command, &rc);
  EXPECT_EQ(rc, 0) << output;
  EXPECT_TRUE(fs::exists(out / "viewer.png")) << output;
  std::printf("%s", output.c_str());
}

}  // namespace
}  // namespace pcmdm::testing
