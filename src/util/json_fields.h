#pragma once
// Optional fields of a model config read at the boundary: absent gives the default, present must
// be in range, else BadInput naming the config ("text encoder \"ff_dim\" must be ...").
#include <nlohmann/json.hpp>
#include <initializer_list>
#include <string>
#include <utility>

namespace pcmdm {

// An integer in [1, 999999]: sizes of layers, heads, frames.
int positive_int_field(const nlohmann::json& j, const char* key, int fallback, const std::string& where,
                       const std::string& what);

// A number in [0, 1): dropout.
double unit_fraction_field(const nlohmann::json& j, const char* key, double fallback, const std::string& where,
                           const std::string& what);

// positive_int_field for each (key, member) of a config: the config's own fields, in one table.
template <class Config>
void read_positive_int_fields(const nlohmann::json& j, Config& config,
                              std::initializer_list<std::pair<const char*, int Config::*>> fields,
                              const std::string& where, const std::string& what) {
  for (const auto& [key, member] : fields) config.*member = positive_int_field(j, key, config.*member, where, what);
}

}  // namespace pcmdm
