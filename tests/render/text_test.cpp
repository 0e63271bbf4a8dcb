// Labels: text is drawn inside its box, and long prompts are cut to fit with "...".
#include <gtest/gtest.h>

#include "render/text.h"

namespace pcmdm::render {
namespace {

TEST(TextLabels, DrawsInkOnlyInsideItsBox) {
  Image img(200, 40, {255, 255, 255});
  const double w = draw_text(img, 10, 5, "walk forward", 14, {0, 0, 0});
  EXPECT_NEAR(w, text_width("walk forward", 14), 1e-9);
  EXPECT_GT(w, 40);
  int ink = 0, outside = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 200; ++x) {
      bool dark = img.pixel(x, y)[0] < 128;
      bool in_box = x >= 9 && x <= 10 + w + 1 && y >= 4 && y <= 5 + line_height(14) + 1;
      ink += dark && in_box;
      outside += dark && !in_box;
    }
  EXPECT_GT(ink, 40);
  EXPECT_EQ(outside, 0);
}

TEST(TextLabels, LongTextIsCutWithEllipsisToFit) {
  const std::string text = "a person walks forward slowly and then turns around to sit down on a chair";
  const std::string cut = fit_text(text, 13, 120);
  EXPECT_LE(text_width(cut, 13), 120);
  ASSERT_GE(cut.size(), 3u);
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
  EXPECT_EQ(fit_text("walk", 13, 120), "walk");
  auto lines = wrap_text(text, 13, 120, 2);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("a person", 0), 0u);
  EXPECT_EQ(lines[1].substr(lines[1].size() - 3), "...");
  for (const auto& l : lines) EXPECT_LE(text_width(l, 13), 120);
}

}  // namespace
}  // namespace pcmdm::render
