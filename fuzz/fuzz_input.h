#pragma once
// The contract every fuzz target checks: a parser given arbitrary bytes returns a value or throws
// BadInput. Any other exception, a crash, a sanitizer report, a leak or a run past libFuzzer's
// -timeout / -rss_limit_mb is a finding (see docs/RELIABILITY.md).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "util/error.h"

namespace pcmdm::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

template <typename Parse>
int run(const uint8_t* data, size_t size, Parse parse) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    parse(bytes);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::BadInput) finding(std::string("internal error on input: ") + e.what());
  }
  return 0;
}

}  // namespace pcmdm::fuzz
