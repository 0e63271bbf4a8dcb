#pragma once
// Animated GIF output through giflib. Frames share one palette; each frame after the first stores
// only the rectangle that changed, with unchanged pixels transparent, so a fixed camera costs
// little more than the moving figure. Delays are in 1/100 s and accumulate without drift.
#include <memory>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/palette.h"

namespace pcmdm::render {

// Delays (1/100 s) of n frames shown every `frame_step` source frames at `fps`: frame i lasts
// round(100 (i+1) step / fps) - round(100 i step / fps), so 30 fps gives 3, 4, 3, 3, 4, 3, ...
std::vector<int> gif_delays(int n_frames, double fps, int frame_step);

class GifWriter {
 public:
  // The palette must have at most 255 colours (index 255 is kept for transparency).
  GifWriter(int width, int height, Palette palette);
  ~GifWriter();
  void add_frame(const Image& frame, int delay_cs);
  std::string finish();  // the GIF file's bytes
  int frames() const { return n_frames_; }

 private:
  struct State;
  std::unique_ptr<State> s_;
  int width_, height_, n_frames_ = 0;
  Palette palette_;
  std::vector<uint8_t> previous_;  // indices of the frame shown so far
};

}  // namespace pcmdm::render
