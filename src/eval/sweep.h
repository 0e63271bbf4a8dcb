#pragma once
// The paper's ablations (Sec. 5.5, Table 3, Figure 5) as sweeps: the whole evaluation protocol run
// once per value of one sampling knob, with the same seeds, into one table and one figure per
// stream (a panel per metric, 95% intervals as error bars, the Real row as a dashed line).
//   inpaint-frames     k of past inpainting (Eq. 8)           -> the "+ inpainting" rows
//   transition-frames  L_Tr of compositional sampling (Eq. 14) -> the "+ compositional" rows
//   guidance           s of classifier-free guidance (Eq. 5)   -> every row chosen by --samplers
#include <string>
#include <vector>

#include "eval/protocol.h"

namespace pcmdm {

struct SweepSpec {
  std::string knob;  // inpaint-frames | transition-frames | guidance
  std::vector<double> values;
};

// "inpaint-frames=2,4,8,12"; throws BadInput naming `where` on an unknown knob, a bad or repeated
// value, or a value outside what the knob allows.
SweepSpec parse_sweep(const std::string& text, const std::string& where);

// The sampler variants ("inpainting", "compositional", "base") a knob acts on; `requested` (from
// --samplers, empty = all) narrows the guidance sweep only.
std::vector<std::string> sweep_variants(const SweepSpec& spec, const std::vector<std::string>& requested);

// The options of one sweep point: `base` with the knob set to `value`.
EvalOptions sweep_point_options(const EvalOptions& base, const std::string& knob, double value);

struct SweepPoint {
  double value = 0;
  EvalReport report;
};

struct SweepResult {
  SweepSpec spec;
  std::vector<SweepPoint> points;
};

// Runs the evaluation at every value (progress through options.on_progress, over all points).
SweepResult run_sweep(MotionClipEvaluator& evaluator, const Dataset& data, const std::vector<EvalMethod>& methods,
                      const EvalOptions& options, const SweepSpec& spec);

std::string sweep_markdown(const SweepResult& sweep);
nlohmann::json sweep_json(const SweepResult& sweep);
// sweep.md, sweep.json and sweep_<knob>_<stream>.png in `dir` (each written atomically).
// Returns the PNG paths.
std::vector<std::string> write_sweep(const std::string& dir, const SweepResult& sweep);

}  // namespace pcmdm
