#include "eval/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "render/chart.h"
#include "render/png_file.h"
#include "render/text.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

struct MetricPanel {
  const char* key;
  const char* title;
};
const MetricPanel kPanels[] = {
    {"fid", "FID (lower is better)"},
    {"r_top3", "R-precision top-3 (higher)"},
    {"mm_dist", "MultimodalDist (lower)"},
    {"diversity", "Diversity (close to Real)"},
    {"td_aligned", "Transition Dist, aligned, m (lower)"},
    {"td", "Transition Dist, not aligned, m (lower)"},
    {"peak_jerk", "Peak Jerk (lower)"},
    {"auj", "Area Under Jerk (lower)"},
};

std::string knob_symbol(const std::string& knob) {
  if (knob == "inpaint-frames") return "k (inpainted frames)";
  if (knob == "transition-frames") return "L_Tr (transition frames)";
  return "s (guidance scale)";
}

std::string format_value(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

const EvalRow* find_row(const StreamResult& st, const std::string& method) {
  for (const EvalRow& row : st.rows)
    if (row.method == method) return &row;
  return nullptr;
}

const MeanInterval* find_metric(const EvalRow* row, const std::string& key) {
  if (row == nullptr) return nullptr;
  auto it = row->metrics.find(key);
  return it == row->metrics.end() ? nullptr : &it->second;
}

// The streams and method names present at the first point, in report order.
std::vector<std::string> stream_names(const SweepResult& sweep) {
  std::vector<std::string> out;
  if (sweep.points.empty()) return out;
  for (const StreamResult& st : sweep.points.front().report.streams)
    if (!st.rows.empty()) out.push_back(st.stream);
  return out;
}
const StreamResult* find_stream(const EvalReport& report, const std::string& name) {
  for (const StreamResult& st : report.streams)
    if (st.stream == name) return &st;
  return nullptr;
}
std::vector<std::string> generated_methods(const StreamResult& st) {
  std::vector<std::string> out;
  for (const EvalRow& row : st.rows)
    if (row.method != "Real") out.push_back(row.method);
  return out;
}

render::Image sweep_figure(const SweepResult& sweep, const std::string& stream) {
  const int panel_w = 460, panel_h = 320, columns = 4, rows = 2, header = 40;
  render::Image figure(panel_w * columns, panel_h * rows + header, {255, 255, 255});
  const StreamResult* first = find_stream(sweep.points.front().report, stream);
  const std::vector<std::string> methods = generated_methods(*first);
  for (int p = 0; p < columns * rows; ++p) {
    const MetricPanel& panel = kPanels[p];
    render::ChartSpec spec;
    spec.title = panel.title;
    spec.x_label = knob_symbol(sweep.spec.knob);
    spec.width = panel_w;
    spec.height = panel_h;
    for (const std::string& method : methods) {
      render::ChartSeries series{method, {}};
      for (const SweepPoint& point : sweep.points) {
        const StreamResult* st = find_stream(point.report, stream);
        if (const MeanInterval* m = st ? find_metric(find_row(*st, method), panel.key) : nullptr)
          series.points.push_back({point.value, m->mean, m->interval});
      }
      spec.series.push_back(std::move(series));
    }
    if (const MeanInterval* real = find_metric(find_row(*first, "Real"), panel.key))
      spec.references.push_back({"Real " + format_value(std::round(real->mean * 1000) / 1000), real->mean});
    render::paste(figure, render::draw_chart(spec), (p % columns) * panel_w, header + (p / columns) * panel_h);
  }
  return figure;
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& where) {
  const size_t eq = text.find('=');
  check_input(eq != std::string::npos && eq > 0 && eq + 1 < text.size(), where,
              "expected KNOB=V1,V2,... (e.g. inpaint-frames=2,4,8,12), got '" + text + "'");
  SweepSpec spec;
  spec.knob = text.substr(0, eq);
  check_input(spec.knob == "inpaint-frames" || spec.knob == "transition-frames" || spec.knob == "guidance", where,
              "unknown knob '" + spec.knob + "' (expected inpaint-frames, transition-frames or guidance)");
  std::stringstream in(text.substr(eq + 1));
  std::string item;
  std::set<double> seen;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    check_input(used == item.size() && !item.empty() && std::isfinite(v), where, "'" + item + "' is not a number");
    if (spec.knob == "guidance") {
      check_input(v >= 0 && v <= 20, where, "guidance values must lie in [0, 20], got " + item);
    } else {
      check_input(v == std::floor(v) && v >= 0 && v <= 60, where,
                  spec.knob + " values must be whole numbers of frames in [0, 60], got " + item);
      check_input(spec.knob != "inpaint-frames" || v >= 1, where, "inpaint-frames values must be at least 1");
      check_input(spec.knob != "transition-frames" || int(v) % 2 == 0, where,
                  "transition-frames values must be even (half of L_Tr comes from each window), got " + item);
    }
    check_input(seen.insert(v).second, where, "value " + item + " is given twice");
    spec.values.push_back(v);
  }
  check_input(!spec.values.empty(), where, "no values after '='");
  check_input(spec.values.size() <= 16, where, "at most 16 values per sweep");
  return spec;
}

std::vector<std::string> sweep_variants(const SweepSpec& spec, const std::vector<std::string>& requested) {
  if (spec.knob == "inpaint-frames") return {"inpainting"};
  if (spec.knob == "transition-frames") return {"compositional"};
  return requested;
}

EvalOptions sweep_point_options(const EvalOptions& base, const std::string& knob, double value) {
  EvalOptions o = base;
  if (knob == "inpaint-frames")
    o.sampler_options.inpaint_frames = int(value);
  else if (knob == "transition-frames")
    o.sampler_options.transition_frames = int(value);
  else
    o.guidance_scale = value;
  return o;
}

SweepResult run_sweep(MotionClipEvaluator& evaluator, const Dataset& data, const std::vector<EvalMethod>& methods,
                      const EvalOptions& options, const SweepSpec& spec) {
  SweepResult result{spec, {}};
  const int64_t n_points = int64_t(spec.values.size());
  for (int64_t i = 0; i < n_points; ++i) {
    EvalOptions o = sweep_point_options(options, spec.knob, spec.values[size_t(i)]);
    if (options.on_progress) {
      // One progress bar over the whole sweep: point i's streams come after those of points < i.
      o.on_progress = [&, i](int64_t done, int64_t total, const std::string& what) {
        options.on_progress(i * total + done, n_points * total,
                            spec.knob + "=" + format_value(spec.values[size_t(i)]) + " " + what);
      };
    }
    result.points.push_back({spec.values[size_t(i)], run_evaluation(evaluator, data, methods, o)});
  }
  return result;
}

std::string sweep_markdown(const SweepResult& sweep) {
  std::string out = "# pcmdm sweep: " + knob_symbol(sweep.spec.knob) + "\n\n";
  if (!sweep.points.empty()) {
    const nlohmann::json& s = sweep.points.front().report.setup;
    out += "Data `" + s.value("dataset", std::string()) + "`; " + std::to_string(s.value("reps", 0)) +
           " repetitions of " + std::to_string(s.value("samples", 0)) + " streams per value, " +
           std::to_string(s.value("steps", 0)) + " diffusion steps, seed " +
           std::to_string(s.value("seed", uint64_t(0))) +
           " (the same streams and noise at every value). Mean ± 95% interval over repetitions.\n";
  }
  for (const std::string& stream : stream_names(sweep)) {
    const StreamResult* first = find_stream(sweep.points.front().report, stream);
    out += "\n## Stream " + stream + "\n\n| " + sweep.spec.knob + " | Method |";
    std::string rule = "|---|---|";
    for (const MetricPanel& p : kPanels) out += std::string(" ") + p.key + " |", rule += "---|";
    out += "\n" + rule + "\n";
    auto add_row = [&](const std::string& value, const EvalRow* row, const std::string& method) {
      out += "| " + value + " | " + method + " |";
      for (const MetricPanel& p : kPanels) {
        const MeanInterval* m = find_metric(row, p.key);
        char cell[64] = "n/a";
        if (m) std::snprintf(cell, sizeof cell, "%.3f ± %.3f", m->mean, m->interval);
        out += std::string(" ") + cell + " |";
      }
      out += "\n";
    };
    add_row("-", find_row(*first, "Real"), "Real");
    for (const SweepPoint& point : sweep.points)
      if (const StreamResult* st = find_stream(point.report, stream))
        for (const EvalRow& row : st->rows)
          if (row.method != "Real") add_row(format_value(point.value), &row, row.method);
  }
  return out;
}

nlohmann::json sweep_json(const SweepResult& sweep) {
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : sweep.points) points.push_back({{"value", p.value}, {"report", report_json(p.report)}});
  return {
      {"format", "pcmdm-eval-sweep-1"}, {"knob", sweep.spec.knob}, {"values", sweep.spec.values}, {"points", points}};
}

std::vector<std::string> write_sweep(const std::string& dir, const SweepResult& sweep) {
  check_input(!sweep.points.empty(), "sweep", "no points to write");
  make_directories(dir);
  write_file_atomic(dir + "/sweep.json", sweep_json(sweep).dump(2) + "\n");
  write_file_atomic(dir + "/sweep.md", sweep_markdown(sweep));
  std::vector<std::string> pngs;
  for (const std::string& stream : stream_names(sweep)) {
    render::Image figure = sweep_figure(sweep, stream);
    const std::string title =
        "Sweep of " + knob_symbol(sweep.spec.knob) + ", stream " + stream + " (mean and 95% interval; dashed: Real)";
    render::draw_text(figure, 16, 10, title, 18, {40, 44, 52}, true);
    pngs.push_back(dir + "/sweep_" + sweep.spec.knob + "_" + stream + ".png");
    render::write_png(pngs.back(), figure);
  }
  return pngs;
}

}  // namespace pcmdm
