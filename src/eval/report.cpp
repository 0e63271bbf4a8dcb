// report.md (the paper's Table 1 and Table 2 layout, per kind of stream) and report.json.
#include <cstdio>
#include <set>

#include "eval/protocol.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

std::string cell(const EvalRow& row, const std::string& key) {
  auto it = row.metrics.find(key);
  if (it == row.metrics.end()) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f ± %.3f", it->second.mean, it->second.interval);
  return buf;
}

std::string table(const StreamResult& s, const std::vector<std::pair<std::string, std::string>>& columns) {
  std::string out = "| Method |";
  std::string rule = "|---|";
  for (const auto& [key, title] : columns) out += " " + title + " |", rule += "---|";
  out += "\n" + rule + "\n";
  for (const EvalRow& row : s.rows) {
    out += "| " + row.method + " |";
    for (const auto& [key, title] : columns) out += " " + cell(row, key) + " |";
    out += "\n";
  }
  return out;
}

// Rows: the actions seen in any row; columns: the methods (Real first); cells: the per-action
// measure stored under "<prefix><action>" (mean root speed, body motion).
std::string per_action_table(const StreamResult& s, const std::string& prefix, int decimals) {
  std::set<std::string> actions;
  for (const EvalRow& row : s.rows)
    for (const auto& [key, m] : row.metrics)
      if (key.rfind(prefix, 0) == 0) actions.insert(key.substr(prefix.size()));
  if (actions.empty()) return "";
  std::string out = "| Action |", rule = "|---|";
  for (const EvalRow& row : s.rows) out += " " + row.method + " |", rule += "---|";
  out += "\n" + rule + "\n";
  for (const std::string& a : actions) {
    out += "| " + a + " |";
    for (const EvalRow& row : s.rows) {
      auto it = row.metrics.find(prefix + a);
      char buf[32] = "n/a";
      if (it != row.metrics.end()) std::snprintf(buf, sizeof buf, "%.*f", decimals, it->second.mean);
      out += std::string(" ") + buf + " |";
    }
    out += "\n";
  }
  return out;
}

std::string stream_title(const std::string& stream) {
  return stream == "pairs" ? "Stream (a): test pairs cut from one clip"
                           : "Stream (b): mixed streams of two different test prompts";
}

}  // namespace

std::string report_markdown(const EvalReport& report) {
  const nlohmann::json& s = report.setup;
  std::string out = "# pcmdm evaluation (paper Tables 1-2)\n\n";
  out += "Data `" + s.value("dataset", std::string()) + "`, split `" + s.value("eval_split", std::string()) + "`; " +
         std::to_string(s.value("reps", 0)) + " repetitions of " + std::to_string(s.value("samples", 0)) +
         " streams; " + std::to_string(s.value("steps", 0)) + " diffusion steps" +
         (s.value("ddim", false) ? " (DDIM)" : "") + ", guidance " +
         std::to_string(s.value("guidance", 0.0)).substr(0, 4) + ", seed " +
         std::to_string(s.value("seed", uint64_t(0))) + ". Values: mean ± 95% interval over repetitions " +
         "(1.96 std / sqrt(reps)). Definitions: docs/EVALUATION.md.\n";
  for (const StreamResult& st : report.streams) {
    out += "\n## " + stream_title(st.stream) + "\n\n";
    if (st.rows.empty()) {
      out += "Not evaluated: the evaluation split has no such streams (" + std::to_string(st.candidates) +
             " candidates).\n";
      continue;
    }
    const bool mixed = st.stream == "mixed";
    out += std::to_string(st.candidates) + " candidate test " + (mixed ? "clips" : "pairs") + ".\n\n";
    out += "### Table 1\n\n";
    out += table(st, {{"fid", mixed ? "FID (segments) ↓" : "FID ↓"},
                      {"r_top1", "R-Precision Top-1 ↑"},
                      {"r_top2", "Top-2 ↑"},
                      {"r_top3", "Top-3 ↑"},
                      {"mm_dist", "MultimodalDist ↓"},
                      {"diversity", "Diversity →"}});
    if (mixed)
      out +=
          "\nReal row: single test clips against their own texts (no real motion exists for two different "
          "prompts); FID of each generated segment against the real test clips.\n";
    out += "\n### FID by segment\n\n";
    if (mixed)
      out += table(st, {{"fid_first", "First segment (text alone) ↓"},
                        {"fid_second", "Second segment (after the first) ↓"}});
    else
      out += table(st, {{"fid_segments", "All segments ↓"},
                        {"fid_first", "First segment (text alone) ↓"},
                        {"fid_second", "Second segment (after the first) ↓"}});
    out += "\nEach segment cut out, re-canonicalised by its first frame and embedded alone, against all real test "
           "clips (the Real row: the real segments). The halves have half the samples: compare them with each other."
           "\n";
    out += "\n### Table 2\n\n";
    out += table(st, {{"td_aligned", "Transition Dist w/ align. ↓"},
                      {"td", "Transition Dist w/out align. ↓"},
                      {"peak_jerk", "Peak Jerk ↓"},
                      {"auj", "AUJ ↓"}});
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "\nTransition distance in metres; jerk per frame^3 (FlowMDM's units) in a window of %d frames; "
                  "ground-truth mean jerk %.5f.\n",
                  s.value("jerk_window", 0), s.value("gt_mean_jerk", 0.0));
    out += buf;
    out += "\n### Plausibility inside segments\n\n";
    out += table(
        st, {{"seg_jerk", "Jerk (mean) ↓"}, {"seg_jerk_peak", "Jerk (peak) ↓"}, {"skating", "Foot skating ratio ↓"}});
    std::string feet;
    for (const auto& f : s.value("foot_joints", nlohmann::json::array()))
      feet += (feet.empty() ? "" : ", ") + f.get<std::string>();
    out +=
        "\nJerk per frame^3 inside each segment (FlowMDM's curve: L1 over x, y, z, maximum over joints), mean and "
        "peak per segment, averaged over segments. Foot skating: the share of foot-joint frames within 5 cm of the "
        "floor (the 2nd percentile of the clip's foot heights) that move faster than 0.5 m/s; foot joints: " +
        feet + ".\n";
    const std::string speeds = per_action_table(st, "speed:", 2);
    if (!speeds.empty()) out += "\n### Mean root speed per action (m/s)\n\n" + speeds;
    const std::string motion = per_action_table(st, "body_motion:", 3);
    if (!motion.empty())
      out += "\n### Body motion per action (m: each joint's RMS distance from its mean position relative to "
             "the root, averaged over the joints; 0 is a held pose)\n\n" + motion;
    const std::string torso = per_action_table(st, "torso_motion:", 3);
    if (!torso.empty())
      out += "\n### Torso motion per action (m: the same over the joints from the root to the head only, which a "
             "bow bends and a wave hardly moves)\n\n" + torso;
  }
  return out;
}

nlohmann::json report_json(const EvalReport& report) {
  nlohmann::json streams = nlohmann::json::object();
  for (const StreamResult& st : report.streams) {
    nlohmann::json rows = nlohmann::json::array();
    for (const EvalRow& row : st.rows) {
      nlohmann::json metrics = nlohmann::json::object();
      for (const auto& [key, m] : row.metrics)
        metrics[key] = {{"mean", m.mean}, {"interval95", m.interval}, {"reps", m.count}};
      rows.push_back({{"method", row.method}, {"metrics", metrics}});
    }
    streams[st.stream] = {{"candidates", st.candidates}, {"rows", rows}};
  }
  return {{"format", "pcmdm-eval-report-1"}, {"setup", report.setup}, {"streams", streams}};
}

void write_report(const std::string& dir, const EvalReport& report) {
  make_directories(dir);
  write_file_atomic(dir + "/report.json", report_json(report).dump(2) + "\n");
  write_file_atomic(dir + "/report.md", report_markdown(report));
}

}  // namespace pcmdm
