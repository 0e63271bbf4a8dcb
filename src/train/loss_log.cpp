#include "train/loss_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/chart.h"
#include "util/atomic_file.h"

namespace pcmdm {

std::string loss_csv_header() { return "step,loss,lr,seconds,grad_norm\n"; }

std::string format_loss_line(const LossRecord& r) {
  char line[160];
  std::snprintf(line, sizeof line, "%lld,%.9g,%.6g,%.3f,%.6g\n", static_cast<long long>(r.step), r.loss, r.lr,
                r.seconds, r.grad_norm);
  return line;
}

std::vector<LossRecord> parse_loss_csv(const std::string& text) {
  std::vector<LossRecord> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    LossRecord r;
    long long step = 0;
    char end = 0;
    if (std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%lf%c", &step, &r.loss, &r.lr, &r.seconds, &r.grad_norm, &end) != 5)
      break;
    r.step = step;
    out.push_back(r);
  }
  return out;
}

std::vector<LossRecord> read_loss_log(const std::string& path, int64_t last_step) {
  if (!file_exists(path)) return {};
  std::vector<LossRecord> records = parse_loss_csv(read_file(path));
  records.erase(std::remove_if(records.begin(), records.end(), [&](auto& r) { return r.step > last_step; }),
                records.end());
  return records;
}

void write_loss_log(const std::string& path, const std::vector<LossRecord>& records) {
  std::string text = loss_csv_header();
  for (const auto& r : records) text += format_loss_line(r);
  write_file_atomic(path, text);
}

// The loss per step (faint) and its running mean over a twentieth of the run, on a log axis.
void plot_loss_curve(const std::vector<LossRecord>& records, const std::string& png_path, const std::string& title) {
  render::ChartSpec spec;
  spec.title = title;
  spec.x_label = "step";
  spec.y_label = "loss (Eq. 7, log scale)";
  spec.log_y = true;
  spec.width = 880, spec.height = 480;
  render::ChartSeries raw{"", {}}, mean{"", {}};
  raw.markers = mean.markers = false;
  raw.line_width = 1.0, raw.opacity = 0.35f, raw.colour = mean.colour = 0;
  mean.line_width = 2.4;
  std::vector<LossRecord> finite;
  for (const auto& r : records)
    if (std::isfinite(r.loss) && r.loss > 0) finite.push_back(r);
  const size_t stride = std::max<size_t>(1, finite.size() / 2000);  // about two points per pixel
  const size_t window = std::max<size_t>(1, finite.size() / 20);
  double sum = 0;
  for (size_t i = 0; i < finite.size(); ++i) {
    sum += finite[i].loss;
    if (i >= window) sum -= finite[i - window].loss;
    if (i % stride != 0 && i + 1 != finite.size()) continue;
    raw.points.push_back({double(finite[i].step), finite[i].loss, 0});
    mean.points.push_back({double(finite[i].step), sum / double(std::min(i + 1, window)), 0});
  }
  if (!finite.empty()) {
    char last[96];
    std::snprintf(last, sizeof last, "step %lld: mean loss %.4g", static_cast<long long>(finite.back().step),
                  sum / double(std::min(finite.size(), window)));
    spec.note = last;
  }
  spec.series = {raw, mean};
  render::write_chart_png(png_path, spec);
}

std::string format_validation_csv(const std::vector<ValidationRecord>& records, const std::vector<int>& levels) {
  std::string out = "step,x0_mse";
  for (int t : levels) out += ",x0_mse_t" + std::to_string(t);
  out += ",joint_error_m,velocity_error_m,seconds\n";
  char buf[64];
  for (const ValidationRecord& r : records) {
    out += std::to_string(r.step);
    std::snprintf(buf, sizeof buf, ",%.6g", r.x0_mse);
    out += buf;
    for (double v : r.x0_mse_per_level) std::snprintf(buf, sizeof buf, ",%.6g", v), out += buf;
    std::snprintf(buf, sizeof buf, ",%.6g,%.6g,%.1f\n", r.joint_error, r.velocity_error, r.seconds);
    out += buf;
  }
  return out;
}

std::vector<ValidationRecord> parse_validation_csv(const std::string& text, int64_t last_step) {
  std::vector<ValidationRecord> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream fields(line);
    std::string f;
    try {
      while (std::getline(fields, f, ',')) v.push_back(std::stod(f));
    } catch (const std::exception&) {
      break;  // a torn last line ends the log
    }
    if (v.size() < 5) break;
    ValidationRecord r;
    r.step = int64_t(v[0]);
    if (r.step > last_step) break;
    r.x0_mse = v[1];
    r.x0_mse_per_level.assign(v.begin() + 2, v.end() - 3);
    r.joint_error = v[v.size() - 3], r.velocity_error = v[v.size() - 2], r.seconds = v.back();
    out.push_back(r);
  }
  return out;
}

void plot_validation_curve(const std::vector<ValidationRecord>& records, const std::string& png_path,
                           const std::string& title) {
  render::ChartSpec spec;
  spec.title = title;
  spec.x_label = "step";
  spec.y_label = "validation (x0 MSE; joint error x10, m)";
  render::ChartSeries mse{"x0 MSE (Eq. 7, mean of levels)", {}}, joints{"joint error x10 (m)", {}},
      velocity{"joint velocity error x100 (m/frame)", {}};
  for (const ValidationRecord& r : records) {
    mse.points.push_back({double(r.step), r.x0_mse, 0});
    joints.points.push_back({double(r.step), 10 * r.joint_error, 0});
    velocity.points.push_back({double(r.step), 100 * r.velocity_error, 0});
  }
  spec.series = {mse, joints, velocity};
  spec.width = 880, spec.height = 480;
  render::write_chart_png(png_path, spec);
}

}  // namespace pcmdm
