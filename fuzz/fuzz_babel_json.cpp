// parse_babel_json, then the pair planner on every sequence it returns.
#include <algorithm>
#include <cmath>

#include "data/babel.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    pcmdm::BabelParseReport report;
    for (const pcmdm::BabelSequence& s : pcmdm::parse_babel_json(bytes, "train.json", &report)) {
      const double frames = std::isfinite(s.duration) ? std::clamp(s.duration * 30, 0.0, 1e5) : 0;
      pcmdm::plan_babel_sequence(s.labels, 30, int(frames), 15, 90);
    }
  });
}
