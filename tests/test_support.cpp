#include "test_support.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace pcmdm::testing {

std::string shared_dir() {
  if (const char* env = std::getenv("PCMDM_SHARED")) return env;
  std::filesystem::path p = std::filesystem::path(PCMDM_SOURCE_DIR).parent_path() / "shared";
  std::error_code ec;
  if (std::filesystem::exists(p / "DESIGN.md", ec)) return p.string();
  return "";
}

std::string make_temp_dir(const std::string& tag) {
  std::filesystem::path p = std::filesystem::temp_directory_path() /
                            ("pcmdm-test-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace pcmdm::testing
