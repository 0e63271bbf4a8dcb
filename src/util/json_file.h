#pragma once
// A JSON file read at the boundary: a missing file or malformed JSON (numbers out of range, like
// 1e999, included) is BadInput naming the path.
#include <nlohmann/json.hpp>
#include <string>

namespace pcmdm {

nlohmann::json read_json_file(const std::string& path);

}  // namespace pcmdm
