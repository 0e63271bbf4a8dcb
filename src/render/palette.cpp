#include "render/palette.h"

#include <algorithm>
#include <limits>

namespace pcmdm::render {
namespace {

struct Box {
  std::vector<std::array<uint8_t, 3>> colors;
  int axis = 0, range = -1;  // the widest channel and its extent

  explicit Box(std::vector<std::array<uint8_t, 3>> c) : colors(std::move(c)) {
    for (int a = 0; a < 3; ++a) {
      uint8_t lo = 255, hi = 0;
      for (const auto& p : colors) lo = std::min(lo, p[a]), hi = std::max(hi, p[a]);
      if (hi - lo > range) range = hi - lo, axis = a;
    }
  }
  std::array<uint8_t, 3> mean() const {
    double s[3] = {0, 0, 0};
    for (const auto& p : colors)
      for (int a = 0; a < 3; ++a) s[a] += p[a];
    std::array<uint8_t, 3> m;
    for (int a = 0; a < 3; ++a) m[a] = uint8_t(s[a] / colors.size() + 0.5);
    return m;
  }
};

}  // namespace

// Median cut over the distinct colours (not weighted by pixel count, so the few colours of the
// figure's edges and the labels get entries even though the background covers most pixels).
Palette Palette::median_cut(const std::vector<Image>& samples, int max_colors) {
  std::vector<bool> seen(1u << 24, false);
  std::vector<std::array<uint8_t, 3>> distinct;
  for (const Image& img : samples)
    for (size_t i = 0; i + 2 < img.rgb.size(); i += 3) {
      const uint32_t c = uint32_t(img.rgb[i]) << 16 | uint32_t(img.rgb[i + 1]) << 8 | img.rgb[i + 2];
      if (!seen[c]) seen[c] = true, distinct.push_back({img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]});
    }
  std::vector<Box> boxes;
  if (!distinct.empty()) boxes.emplace_back(std::move(distinct));
  while (int(boxes.size()) < max_colors) {
    int pick = -1;
    double best = 0;
    for (size_t b = 0; b < boxes.size(); ++b) {
      double score = double(boxes[b].range) * boxes[b].colors.size();
      if (boxes[b].range > 0 && score > best) best = score, pick = int(b);
    }
    if (pick < 0) break;
    auto px = std::move(boxes[pick].colors);
    const int axis = boxes[pick].axis;
    auto mid = px.begin() + px.size() / 2;
    std::nth_element(px.begin(), mid, px.end(), [axis](auto& a, auto& b) { return a[axis] < b[axis]; });
    std::vector<std::array<uint8_t, 3>> upper(mid, px.end());
    px.erase(mid, px.end());
    boxes[pick] = Box(std::move(px));
    boxes.emplace_back(std::move(upper));
  }
  Palette p;
  for (const Box& b : boxes) p.colors_.push_back(b.mean());
  if (p.colors_.empty()) p.colors_.push_back({0, 0, 0});
  p.lookup_.assign(64 * 64 * 64, -1);
  return p;
}

uint8_t Palette::index_of(const uint8_t* rgb) {
  const int cell = (rgb[0] >> 2) << 12 | (rgb[1] >> 2) << 6 | (rgb[2] >> 2);
  if (lookup_[cell] >= 0) return uint8_t(lookup_[cell]);
  const int c[3] = {(rgb[0] & ~3) + 2, (rgb[1] & ~3) + 2, (rgb[2] & ~3) + 2};  // cell centre
  int best = 0, best_d = std::numeric_limits<int>::max();
  for (size_t i = 0; i < colors_.size(); ++i) {
    int d = 0;
    for (int a = 0; a < 3; ++a) d += (colors_[i][a] - c[a]) * (colors_[i][a] - c[a]);
    if (d < best_d) best_d = d, best = int(i);
  }
  lookup_[cell] = int16_t(best);
  return uint8_t(best);
}

}  // namespace pcmdm::render
