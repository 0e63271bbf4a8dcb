#pragma once
// The probes' "--name value" flags: the value after the first "--name", or the fallback.
// Diagnostic programs, not user commands: no validation beyond what each probe checks itself.
#include <cstring>
#include <string>

namespace pcmdm {

inline std::string probe_arg(int argc, char** argv, const char* name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return argv[i + 1];
  return fallback;
}

}  // namespace pcmdm
