#pragma once
// What the rest of the program knows about a sampler without running it: its name, what it is
// for, whether a serve session can grow prompt by prompt with it, which row of the paper's tables
// it is, and how many frames the network sees for each segment (its margin). Plain C++ (no
// LibTorch): request parsers validate against these before any tensor exists. Each sampler
// declares its own (in <name>_sampler.cpp); samplers.def lists them.
#include <functional>
#include <string>
#include <vector>

#include "sampling/sampler_options.h"

namespace pcmdm {

enum class TableRow {
  MdmBase,    // the MDM row of Tables 1-2 (each segment on its own)
  PcmdmBase,  // the PCMDM row (each segment on the previous one's past)
  Plus,       // a "<model> + <name>" row
};

struct SamplerInfo {
  std::string name;
  std::string summary;          // one line, for --help and GET /api/model
  bool streams = false;         // a serve session can append prompts one at a time
  std::string why_not_streams;  // when !streams: what to use instead (the API's 400)
  TableRow table_row = TableRow::Plus;
  // Throws BadInput (naming the flag) when the options do not suit this sampler.
  std::function<void(const SamplerOptions&)> check_options;
  // Frames the network denoises for segment i of `lengths` (L_i plus the sampler's margin);
  // throws BadInput naming "prompt i+1" when the segment is too short for the margin.
  std::function<int(size_t i, const std::vector<int>& lengths, const SamplerOptions&)> window_frames;
};

// The names of `samplers`, joined by `separator` ("independent|autoregressive|...").
std::string joined_names(const std::vector<SamplerInfo>& samplers, const std::string& separator);
std::vector<std::string> names_of(const std::vector<SamplerInfo>& samplers, bool streaming_only = false);
// The entry called `name`; BadInput naming `where` and the choices otherwise.
const SamplerInfo& find_sampler(const std::vector<SamplerInfo>& samplers, const std::string& name,
                                const std::string& where);
// Validates a plan of segment lengths: N >= 1, every L_i >= 1, the sampler's options and
// margins, and every window within the network's max_frames.
void check_plan(const SamplerInfo& sampler, const std::vector<int>& lengths, const SamplerOptions& options,
                int max_frames);

}  // namespace pcmdm
