// The sweep charts: round ticks, points and error bars where the data puts them, the reference
// line drawn, and no crash on empty or non-finite input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/chart.h"
#include "test_support.h"

namespace pcmdm::render {
namespace {

bool is_blueish(const Image& img, int x, int y) {
  const Color c = img.color_at(x, y);
  return c.b > 120 && c.r < 120 && c.b - c.r > 60;
}
bool is_reddish(const Image& img, int x, int y) {
  const Color c = img.color_at(x, y);
  return c.r > 150 && c.g < 140 && c.r - c.b > 60;
}
int count_pixels(const Image& img, bool (*pred)(const Image&, int, int)) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += pred(img, x, y);
  return n;
}

TEST(Chart, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  auto t = nice_ticks(0.013, 0.087, 6);
  ASSERT_GE(t.size(), 3u);
  EXPECT_NEAR(t[1] - t[0], 0.02, 1e-12);  // a span of 0.074 in about 6 steps
  EXPECT_GE(t.front(), 0.013 - 1e-12);
  EXPECT_LE(t.back(), 0.087 + 1e-12);
  EXPECT_TRUE(nice_ticks(1, 1, 5).empty());
}

TEST(Chart, PointsRiseWithTheirValues) {
  ChartSpec spec;
  spec.title = "TD against k";
  spec.series = {{"PCMDM", {{2, 0.1, 0.01}, {4, 0.5, 0.02}, {8, 0.9, 0.05}}}};
  const Image img = draw_chart(spec);
  // Mean row of the series' colour in the left third vs the right third of the plot.
  auto mean_row = [&](int x_begin, int x_end) {
    double sum = 0;
    int n = 0;
    for (int y = 90; y < img.height - 60; ++y)
      for (int x = x_begin; x < x_end; ++x)
        if (is_blueish(img, x, y)) sum += y, ++n;
    return n ? sum / n : NAN;
  };
  const double left = mean_row(90, 200), right = mean_row(img.width - 160, img.width - 30);
  ASSERT_TRUE(std::isfinite(left) && std::isfinite(right));
  EXPECT_GT(left, right + 100) << "higher values must be drawn higher up";
}

// On a log axis 10 lies halfway between 1 and 100 (a linear one would put it near the bottom), and
// points <= 0 are left out instead of breaking the axis.
TEST(Chart, LogAxisPutsEqualRatiosAtEqualHeights) {
  ChartSpec spec;
  spec.log_y = true;
  spec.series = {{"", {{0, 1, 0}, {1, 10, 0}, {2, 100, 0}, {3, -5, 0}}}};
  const Image img = draw_chart(spec);
  auto row_of = [&](int x_centre) {
    double sum = 0;
    int n = 0;
    for (int y = 60; y < img.height - 58; ++y)
      for (int x = x_centre - 3; x <= x_centre + 3; ++x)
        if (is_blueish(img, x, y)) sum += y, ++n;
    return n ? sum / n : NAN;
  };
  // x = 0..2 (3 is skipped) padded by 6 %: the frame's x spans [-0.12, 2.12] over [84, w - 28].
  const double w = img.width - 84 - 28;
  auto px = [&](double x) { return int(84 + w * (x + 0.12) / 2.24); };
  const double y1 = row_of(px(0)), y10 = row_of(px(1)), y100 = row_of(px(2));
  ASSERT_TRUE(std::isfinite(y1) && std::isfinite(y10) && std::isfinite(y100));
  EXPECT_NEAR(y10, 0.5 * (y1 + y100), 4.0);
  EXPECT_GT(y1, y100 + 100);
}

TEST(Chart, ReferenceLineIsDrawnAtItsValue) {
  ChartSpec spec;
  spec.series = {{"", {{1, 0.0, 0}, {2, 1.0, 0}}}};
  ChartSpec with_ref = spec;
  with_ref.references = {{"Real", 0.5}};
  EXPECT_EQ(count_pixels(draw_chart(spec), is_reddish), 0);
  const Image img = draw_chart(with_ref);
  EXPECT_GT(count_pixels(img, is_reddish), 200);
  // 0.5 is the middle of the data, so the dashed line runs through the middle of the plot area.
  int lowest = img.height, highest = 0;
  for (int y = 0; y < img.height; ++y)
    if (is_reddish(img, img.width / 2 - 40, y) || is_reddish(img, img.width / 2, y) ||
        is_reddish(img, img.width / 2 + 40, y))
      lowest = std::min(lowest, y), highest = std::max(highest, y);
  const double middle = 60 + (img.height - 60 - 58) / 2.0;
  EXPECT_NEAR((lowest + highest) / 2.0, middle, 6);
}

TEST(Chart, EmptyAndNonFiniteInputStillDraws) {
  ChartSpec spec;
  spec.series = {{"", {{1, NAN, 0}, {2, INFINITY, 0}}}};
  const Image img = draw_chart(spec);
  EXPECT_EQ(img.width, spec.width);
  EXPECT_EQ(count_pixels(img, is_blueish), 0);
  const std::string dir = testing::make_temp_dir("chart");
  write_chart_png(dir + "/c.png", spec);
  EXPECT_GT(std::filesystem::file_size(dir + "/c.png"), 100u);
}

}  // namespace
}  // namespace pcmdm::render
