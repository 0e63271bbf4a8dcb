#pragma once
// The probes' "--name value" flags: the value after the first "--name", or the fallback, and the
// same read as a number, refused with the flag's name when it is not one.
#include <cstring>
#include <string>

#include "util/error.h"

namespace pcmdm {

inline std::string probe_arg(int argc, char** argv, const char* name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return argv[i + 1];
  return fallback;
}

inline double probe_number(int argc, char** argv, const char* name, double fallback) {
  const std::string text = probe_arg(argc, argv, name, "");
  if (text.empty()) return fallback;
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  check_input(used == text.size(), name, "expected a number, got \"" + text + "\"");
  return v;
}

}  // namespace pcmdm
