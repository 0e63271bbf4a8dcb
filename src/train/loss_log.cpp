#include "train/loss_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/chart.h"
#include "render/image.h"
#include "render/png_file.h"
#include "render/text.h"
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

namespace {

using render::Color;
using render::Image;
using render::Vec2;

struct Plot {
  int left = 78, right = 24, top = 60, bottom = 52;
  int width = 880, height = 480;
  double x_max = 1, y_lo = -2, y_hi = 0;  // y in log10 units
  Vec2 at(double step, double loss) const {
    const double w = width - left - right, h = height - top - bottom;
    const double y = std::log10(std::max(loss, 1e-30));
    return {left + w * step / x_max, top + h * (1.0 - (y - y_lo) / (y_hi - y_lo))};
  }
};

std::string tick_label(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

double nice_step(double range, int target_ticks) {
  const double raw = range / target_ticks, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

void draw_axes(Image& img, const Plot& p, const std::string& title) {
  const Color grid{225, 228, 234}, ink{60, 64, 72};
  const bool narrow = p.y_hi - p.y_lo < 0.7;  // less than a decade shown: label every line
  for (int decade = int(std::floor(p.y_lo)); decade <= int(std::ceil(p.y_hi)); ++decade) {
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, decade), lv = std::log10(v);
      if (lv < p.y_lo - 1e-9 || lv > p.y_hi + 1e-9) continue;
      const double y = p.at(0, v).y;
      draw_line(img, {double(p.left), y}, {double(p.width - p.right), y}, m == 1 ? 1.2 : 0.6, grid);
      if (m == 1 || m == 2 || m == 5 || narrow) {
        const std::string label = tick_label(v);
        render::draw_text(img, p.left - 8 - render::text_width(label, 13), y - 8, label, 13, ink);
      }
    }
  }
  const double step = nice_step(p.x_max, 6);
  for (double x = 0; x <= p.x_max + 1e-9; x += step) {
    const double px = p.at(x, 1).x;
    draw_line(img, {px, double(p.top)}, {px, double(p.height - p.bottom)}, 0.6, grid);
    const std::string label = tick_label(x);
    render::draw_text(img, px - render::text_width(label, 13) / 2, p.height - p.bottom + 6, label, 13, ink);
  }
  draw_line(img, {double(p.left), double(p.height - p.bottom)},
            {double(p.width - p.right), double(p.height - p.bottom)}, 1.2, ink);
  draw_line(img, {double(p.left), double(p.top)}, {double(p.left), double(p.height - p.bottom)}, 1.2, ink);
  render::draw_text(img, p.left, 8, title, 16, ink, true);
  render::draw_text(img, (p.width - render::text_width("step", 13)) / 2, p.height - 22, "step", 13, ink);
  render::draw_text(img, 8, p.top - 24, "loss (Eq. 7, log scale)", 13, ink);
}

}  // namespace

void plot_loss_curve(const std::vector<LossRecord>& records, const std::string& png_path, const std::string& title) {
  Plot p;
  Image img(p.width, p.height, {255, 255, 255});
  std::vector<LossRecord> finite;
  for (const auto& r : records)
    if (std::isfinite(r.loss) && r.loss > 0) finite.push_back(r);
  if (!finite.empty()) {
    double lo = finite[0].loss, hi = lo;
    for (const auto& r : finite) lo = std::min(lo, r.loss), hi = std::max(hi, r.loss);
    const double pad = 0.04 * std::max(std::log10(hi / lo), 0.25);  // a little air above and below
    p.y_lo = std::log10(lo) - pad;
    p.y_hi = std::log10(hi) + pad;
    if (p.y_hi - p.y_lo < 0.3) {  // a flat curve still gets a readable axis
      const double mid = 0.5 * (p.y_lo + p.y_hi);
      p.y_lo = mid - 0.15;
      p.y_hi = mid + 0.15;
    }
    p.x_max = std::max<double>(1, double(finite.back().step));
  }
  draw_axes(img, p, title);
  if (!finite.empty()) {
    const size_t stride = std::max<size_t>(1, finite.size() / 2000);  // about two points per pixel
    const size_t window = std::max<size_t>(1, finite.size() / 20);
    std::vector<Vec2> raw, mean;
    double sum = 0;
    for (size_t i = 0; i < finite.size(); ++i) {
      sum += finite[i].loss;
      if (i >= window) sum -= finite[i - window].loss;
      if (i % stride != 0 && i + 1 != finite.size()) continue;
      raw.push_back(p.at(double(finite[i].step), finite[i].loss));
      mean.push_back(p.at(double(finite[i].step), sum / double(std::min(i + 1, window))));
    }
    draw_polyline(img, raw, 1.0, render::hex_color(0x9db8e0), 0.8f);
    draw_polyline(img, mean, 2.4, render::hex_color(0x1f4e9c));
    char last[96];
    std::snprintf(last, sizeof last, "step %lld: mean loss %.4g", static_cast<long long>(finite.back().step),
                  sum / double(std::min(finite.size(), window)));
    render::draw_text(img, p.width - p.right - render::text_width(last, 13), 10, last, 13, {60, 64, 72});
  }
  render::write_png(png_path, img);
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
