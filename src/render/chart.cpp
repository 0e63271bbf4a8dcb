#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/png_file.h"
#include "render/text.h"

namespace pcmdm::render {
namespace {

const Color kInk{60, 64, 72}, kGrid{225, 228, 234}, kReference{200, 70, 60};
const Color kSeries[] = {hex_color(0x1f4e9c), hex_color(0x2a9d8f), hex_color(0xe9a23b), hex_color(0x8e5bb5)};

struct Frame {
  int left = 84, right = 28, top = 60, bottom = 58, width = 0, height = 0;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  Vec2 at(double x, double y) const {
    const double w = width - left - right, h = height - top - bottom;
    return {left + w * (x - x_lo) / (x_hi - x_lo), top + h * (1.0 - (y - y_lo) / (y_hi - y_lo))};
  }
};

// Decimals enough to tell ticks `step` apart.
std::string tick_label(double v, double step) {
  const int decimals = std::clamp(int(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  char s[48];
  std::snprintf(s, sizeof s, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return s;
}

void widen_if_flat(double& lo, double& hi) {
  if (hi - lo > 1e-12 * std::max(1.0, std::abs(hi))) return;
  const double pad = std::abs(lo) > 0 ? 0.1 * std::abs(lo) : 0.5;
  lo -= pad;
  hi += pad;
}

void draw_dashed(Image& img, Vec2 a, Vec2 b, double width, const Color& c) {
  const double length = std::hypot(b.x - a.x, b.y - a.y), dash = 8, gap = 5;
  for (double s = 0; s < length; s += dash + gap) {
    const double e = std::min(s + dash, length);
    draw_line(img, {a.x + (b.x - a.x) * s / length, a.y + (b.y - a.y) * s / length},
              {a.x + (b.x - a.x) * e / length, a.y + (b.y - a.y) * e / length}, width, c);
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) ticks.push_back(v);
  return ticks;
}

// Log-axis ticks: 1, 2 and 5 x 10^k inside [lo, hi] (log10 units); every mantissa when less than a
// decade is shown.
std::vector<std::pair<double, bool>> log_ticks(double lo, double hi) {
  std::vector<std::pair<double, bool>> ticks;  // (value, labelled)
  const bool narrow = hi - lo < 0.7;
  for (int decade = int(std::floor(lo)); decade <= int(std::ceil(hi)); ++decade)
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, decade), lv = std::log10(v);
      if (lv >= lo - 1e-9 && lv <= hi + 1e-9) ticks.push_back({v, m == 1 || m == 2 || m == 5 || narrow});
    }
  return ticks;
}

Image draw_chart(const ChartSpec& spec) {
  // On a log axis every y is drawn at log10(y); the frame works in those units.
  const auto axis_y = [&](double y) { return spec.log_y ? (y > 0 ? std::log10(y) : NAN) : y; };
  Frame f;
  f.width = spec.width;
  f.height = spec.height;
  Image img(f.width, f.height, {255, 255, 255});

  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const auto& s : spec.series)
    for (const auto& p : s.points) {
      if (!std::isfinite(axis_y(p.mean)) || !std::isfinite(p.x)) continue;
      const double half = std::isfinite(p.interval) && !spec.log_y ? std::abs(p.interval) : 0;
      x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, axis_y(p.mean) - half), y_hi = std::max(y_hi, axis_y(p.mean) + half);
    }
  const bool has_data = std::isfinite(x_lo);
  for (const auto& r : spec.references)
    if (std::isfinite(axis_y(r.y))) y_lo = std::min(y_lo, axis_y(r.y)), y_hi = std::max(y_hi, axis_y(r.y));
  if (!std::isfinite(y_lo)) y_lo = 0, y_hi = 1;
  if (!has_data) x_lo = 0, x_hi = 1;
  widen_if_flat(x_lo, x_hi);
  widen_if_flat(y_lo, y_hi);
  if (spec.log_y && y_hi - y_lo < 0.3) {  // a flat curve still gets a readable axis
    const double mid = 0.5 * (y_lo + y_hi);
    y_lo = mid - 0.15, y_hi = mid + 0.15;
  }
  const double x_pad = 0.06 * (x_hi - x_lo), y_pad = 0.08 * (y_hi - y_lo);
  f.x_lo = x_lo - x_pad, f.x_hi = x_hi + x_pad, f.y_lo = y_lo - y_pad, f.y_hi = y_hi + y_pad;

  const auto y_ticks = nice_ticks(f.y_lo, f.y_hi, 6), x_ticks = nice_ticks(f.x_lo, f.x_hi, 7);
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1;
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1;
  if (spec.log_y) {
    for (auto [v, labelled] : log_ticks(f.y_lo, f.y_hi)) {
      const double y = f.at(f.x_lo, std::log10(v)).y;
      draw_line(img, {double(f.left), y}, {double(f.width - f.right), y}, 0.8, kGrid);
      char label[32];
      std::snprintf(label, sizeof label, "%g", v);
      if (labelled) draw_text(img, f.left - 8 - text_width(label, 13), y - 8, label, 13, kInk);
    }
  }
  for (double v : spec.log_y ? std::vector<double>{} : y_ticks) {
    const double y = f.at(f.x_lo, v).y;
    draw_line(img, {double(f.left), y}, {double(f.width - f.right), y}, 0.8, kGrid);
    const std::string label = tick_label(v, y_step);
    draw_text(img, f.left - 8 - text_width(label, 13), y - 8, label, 13, kInk);
  }
  for (double v : x_ticks) {
    const double x = f.at(v, f.y_lo).x;
    draw_line(img, {x, double(f.top)}, {x, double(f.height - f.bottom)}, 0.6, kGrid);
    const std::string label = tick_label(v, x_step);
    draw_text(img, x - text_width(label, 13) / 2, f.height - f.bottom + 6, label, 13, kInk);
  }
  const double x0 = f.left, x1 = f.width - f.right, y0 = f.top, y1 = f.height - f.bottom;
  draw_line(img, {x0, y1}, {x1, y1}, 1.2, kInk);
  draw_line(img, {x0, y0}, {x0, y1}, 1.2, kInk);
  draw_text(img, f.left, 10, fit_text(spec.title, 16, f.width - f.left - f.right, true), 16, kInk, true);
  draw_text(img, (f.width - text_width(spec.x_label, 13)) / 2, f.height - 24, spec.x_label, 13, kInk);
  draw_text(img, 8, f.top - 24, spec.y_label, 13, kInk);
  if (!spec.note.empty()) draw_text(img, f.width - f.right - text_width(spec.note, 13), 12, spec.note, 13, kInk);

  for (const auto& r : spec.references) {
    if (!std::isfinite(axis_y(r.y))) continue;
    const double y = f.at(f.x_lo, axis_y(r.y)).y;
    draw_dashed(img, {x0, y}, {x1, y}, 1.6, kReference);
    draw_text(img, x1 - 4 - text_width(r.label, 12), y - 17, r.label, 12, kReference);
  }

  double legend_x = f.left + 10;
  for (size_t i = 0; i < spec.series.size(); ++i) {
    const auto& s = spec.series[i];
    const size_t palette = sizeof kSeries / sizeof kSeries[0];
    const Color c = kSeries[(s.colour >= 0 ? size_t(s.colour) : i) % palette];
    std::vector<ChartPoint> pts;
    for (const auto& p : s.points)
      if (std::isfinite(axis_y(p.mean)) && std::isfinite(p.x)) pts.push_back({p.x, axis_y(p.mean), p.interval});
    std::sort(pts.begin(), pts.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.x < b.x; });
    std::vector<Vec2> line;
    for (const auto& p : pts) {
      const Vec2 centre = f.at(p.x, p.mean);
      line.push_back(centre);
      if (std::isfinite(p.interval) && p.interval > 0 && !spec.log_y) {
        const Vec2 lo = f.at(p.x, p.mean - p.interval), hi = f.at(p.x, p.mean + p.interval);
        draw_line(img, lo, hi, 1.4, c);
        draw_line(img, {lo.x - 5, lo.y}, {lo.x + 5, lo.y}, 1.4, c);
        draw_line(img, {hi.x - 5, hi.y}, {hi.x + 5, hi.y}, 1.4, c);
      }
    }
    draw_polyline(img, line, s.line_width, c, s.opacity);
    if (s.markers)
      for (const auto& v : line) draw_disc(img, v, 4.0, c);
    if (!s.label.empty()) {
      draw_disc(img, {legend_x + 5, f.top + 12.0}, 4.5, c);
      legend_x += 14 + draw_text(img, legend_x + 14, f.top + 4.0, s.label, 12, kInk) + 18;
    }
  }
  if (!has_data) {
    const std::string msg = "no data";
    draw_text(img, (f.width - text_width(msg, 16)) / 2, f.height / 2.0 - 8, msg, 16, kInk);
  }
  return img;
}

void write_chart_png(const std::string& path, const ChartSpec& spec) { write_png(path, draw_chart(spec)); }

}  // namespace pcmdm::render
