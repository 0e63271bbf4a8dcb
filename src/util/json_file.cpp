#include "util/json_file.h"

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

nlohmann::json read_json_file(const std::string& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // also out_of_range: "1e999"
    fail_input(path, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace pcmdm
