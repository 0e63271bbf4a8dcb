#pragma once
// MP4 output by piping raw RGB frames into the `ffmpeg` program (H.264, yuv420p, plays in
// browsers). The file appears atomically: ffmpeg writes a temporary file that is renamed at the end.
#include <cstdio>
#include <string>

#include "render/image.h"

namespace pcmdm::render {

std::string find_on_path(const std::string& program);  // "" when not found
bool ffmpeg_available();

class Mp4Writer {
 public:
  // Throws BadInput naming `path` when ffmpeg is not on PATH. Width and height must be even.
  Mp4Writer(const std::string& path, int width, int height, double fps);
  ~Mp4Writer();  // without finish(): stops ffmpeg and removes the temporary file
  void add_frame(const Image& frame);
  void finish();

 private:
  std::string path_, tmp_;
  int width_, height_;
  FILE* pipe_ = nullptr;
};

}  // namespace pcmdm::render
