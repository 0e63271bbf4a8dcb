#pragma once
// The evaluation protocol of the paper's Tables 1-2 (Sec. 5.2, docs/EVALUATION.md): for every
// method (a trained model and a sampler) and for the real data, repetitions of N streams drawn from
// the evaluation split, scored with the MotionCLIP evaluator and on joint positions.
//   stream "pairs": test pairs cut from one clip (prompts and lengths of both segments); the real
//                   continuous pair is the counterpart, so FID is against the real test pairs.
//   stream "mixed": two different test prompts (two test clips with different texts); no real
//                   counterpart: FID is of each generated segment against the real test clips.
// See docs/EVALUATION.md for every definition and what differs from the paper.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "eval/metrics.h"
#include "eval/motion_clip.h"
#include "model/motion_model.h"
#include "sampling/sampler.h"

namespace pcmdm {

// One row of the tables: "MDM + inpainting" = the MDM network with the inpainting sampler.
struct EvalMethod {
  std::string name;
  MotionModel* model = nullptr;
  std::string sampler;  // independent | autoregressive | inpainting | compositional
};

// MDM (past_frames = 0) or PCMDM, from the model's config.
bool is_pcmdm(const MotionModel& model);
// The paper's rows for the given models (either may be null): MDM / PCMDM (independent resp.
// autoregressive sampler), "+ inpainting", "+ compositional"; `variants` picks among
// {"base", "inpainting", "compositional"} (empty = all).
std::vector<EvalMethod> paper_methods(MotionModel* mdm, MotionModel* pcmdm, const std::vector<std::string>& variants);

struct EvalOptions {
  int reps = 10;
  int samples = 1000;  // streams per repetition
  int steps = 1000;    // diffusion steps (fewer = respaced)
  bool ddim = false;
  double guidance_scale = 2.0;
  SamplerOptions sampler_options;
  uint64_t seed = 0;
  bool pairs_stream = true, mixed_stream = true;
  int pool_size = 32;  // R-precision pools
  int diversity_pairs = 300;
  int jerk_window = 30;  // frames around each transition (FlowMDM: 30 on BABEL); capped at 2 min_len
  // Progress: streams generated so far, of all to generate.
  std::function<void(int64_t done, int64_t total, const std::string& what)> on_progress;
};

// Metric keys in rows: fid, r_top1, r_top2, r_top3, mm_dist, diversity, td, td_aligned,
// peak_jerk, auj. A missing key is "n/a".
struct EvalRow {
  std::string method;
  std::map<std::string, MeanInterval> metrics;
};

struct StreamResult {
  std::string stream;         // "pairs" | "mixed"
  std::vector<EvalRow> rows;  // "Real" first
  int candidates = 0;         // test samples the streams are drawn from
};

struct EvalReport {
  std::vector<StreamResult> streams;
  nlohmann::json setup;  // options, models, evaluator, data, gt mean jerk, ...
};

EvalReport run_evaluation(MotionClipEvaluator& evaluator, const Dataset& data, const std::vector<EvalMethod>& methods,
                          const EvalOptions& options);

std::string report_markdown(const EvalReport& report);  // Table 1 and Table 2 per stream
nlohmann::json report_json(const EvalReport& report);
void write_report(const std::string& dir, const EvalReport& report);  // report.md + report.json, atomic

// Joint positions (Y up, metres) and per-frame heading (yaw about +Y, radians) of unnormalised
// features [n_frames, dim], as generate_stream computes joints.
struct MotionTrack {
  JointTrack joints;
  std::vector<double> heading;
};
MotionTrack motion_track(const Skeleton& skeleton, double fps, const std::vector<double>& features, int dim);

// Features of frames [first, first + n) of a stream, re-canonicalised by their own first frame
// (as a real clip is), float.
std::vector<float> recanonicalised_segment(const Skeleton& skeleton, double fps, const FeatureOptions& options,
                                           const std::vector<double>& features, int dim, int first, int n);

}  // namespace pcmdm
