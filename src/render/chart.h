#pragma once
// A small line chart for measured results: one or more series of (x, mean, +-interval) points drawn
// with error bars, optional horizontal reference lines (e.g. the Real row), linear axes with round
// ticks (or a log y axis), a title and axis labels. Used for the ablation sweeps (`pcmdm eval
// --sweep`) and the training curves (loss.png, val.png).
#include <string>
#include <vector>

#include "render/image.h"

namespace pcmdm::render {

struct ChartPoint {
  double x = 0, mean = 0, interval = 0;  // interval: half-width of the error bar (0 = none)
};

struct ChartSeries {
  std::string label;
  std::vector<ChartPoint> points;  // drawn in x order
  // Dense series (a loss per step) are drawn as a plain line: no markers, optionally faint.
  bool markers = true;
  double line_width = 2.2;
  float opacity = 1.0f;
  int colour = -1;  // index into the palette; -1 = the series' own index
};

struct ChartReference {
  std::string label;
  double y = 0;
};

struct ChartSpec {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  std::vector<ChartReference> references;  // dashed horizontal lines
  bool log_y = false;  // log10 y axis (1-2-5 labels per decade); points <= 0 are skipped
  std::string note;    // a line at the top right (e.g. the last value)
  int width = 720, height = 440;
};

// Points with non-finite means are skipped; a chart without any finite point still draws its axes
// and says "no data".
Image draw_chart(const ChartSpec& spec);
void write_chart_png(const std::string& path, const ChartSpec& spec);

// Round tick values covering [lo, hi], about `target` of them (1, 2, 5 x 10^k steps).
std::vector<double> nice_ticks(double lo, double hi, int target);

}  // namespace pcmdm::render
