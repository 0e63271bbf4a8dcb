#pragma once
// Helpers shared by the tests: where ../shared is, and temp folders.
#include <string>

namespace pcmdm::testing {
// Path of ../shared (or $PCMDM_SHARED), or "" when absent; tests that need it GTEST_SKIP() with
// a message naming what is missing.
std::string shared_dir();
std::string make_temp_dir(const std::string& tag);
}  // namespace pcmdm::testing

#define PCMDM_REQUIRE_SHARED(path_var, rel)                                              \
  std::string path_var = ::pcmdm::testing::shared_dir();                                 \
  if (path_var.empty()) GTEST_SKIP() << "../shared not found (set PCMDM_SHARED)";        \
  path_var += "/" rel
