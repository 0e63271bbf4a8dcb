#include "util/json_fields.h"

#include "util/error.h"

namespace pcmdm {

int positive_int_field(const nlohmann::json& j, const char* key, int fallback, const std::string& where,
                       const std::string& what) {
  if (!j.contains(key)) return fallback;
  const nlohmann::json& v = j[key];
  check_input(v.is_number_integer() && v.get<int64_t>() > 0 && v.get<int64_t>() < 1'000'000, where,
              what + " \"" + key + "\" must be a positive integer");
  return v.get<int>();
}

double unit_fraction_field(const nlohmann::json& j, const char* key, double fallback, const std::string& where,
                           const std::string& what) {
  if (!j.contains(key)) return fallback;
  const nlohmann::json& v = j[key];
  check_input(v.is_number() && v.get<double>() >= 0.0 && v.get<double>() < 1.0, where,
              what + " \"" + key + "\" must be a number in [0, 1)");
  return v.get<double>();
}

}  // namespace pcmdm
