#pragma once
// A 256-colour palette for GIF frames, by median cut over sample frames (one palette for the
// whole animation, so colours do not flicker between frames), and a fast nearest-colour lookup.
#include <array>
#include <cstdint>
#include <vector>

#include "render/image.h"

namespace pcmdm::render {

class Palette {
 public:
  // At most `max_colors` (<= 256) colours from the pixels of `samples`.
  static Palette median_cut(const std::vector<Image>& samples, int max_colors);
  const std::vector<std::array<uint8_t, 3>>& colors() const { return colors_; }
  uint8_t index_of(const uint8_t* rgb);  // the nearest colour (cached on a 6-bit grid)

 private:
  std::vector<std::array<uint8_t, 3>> colors_;
  std::vector<int16_t> lookup_;  // 64^3 cells, -1 = not computed yet
};

}  // namespace pcmdm::render
