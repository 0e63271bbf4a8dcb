#include "render/gif_file.h"

#include <gif_lib.h>

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace pcmdm::render {

static constexpr int kTransparent = 255;

std::vector<int> gif_delays(int n_frames, double fps, int frame_step) {
  std::vector<int> d(std::max(n_frames, 0));
  auto at = [&](int i) { return std::llround(100.0 * i * frame_step / fps); };
  for (int i = 0; i < n_frames; ++i) d[i] = int(at(i + 1) - at(i));
  return d;
}

struct GifWriter::State {
  std::string bytes;
  GifFileType* gif = nullptr;
};

static int append_bytes(GifFileType* gif, const GifByteType* data, int n) {
  static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), size_t(n));
  return n;
}

static void check_gif(int status, GifFileType* gif, const char* what) {
  if (status != GIF_OK) fail_internal(std::string("giflib: ") + what + ": " + GifErrorString(gif->Error));
}

GifWriter::GifWriter(int width, int height, Palette palette)
    : s_(new State), width_(width), height_(height), palette_(std::move(palette)) {
  if (palette_.colors().size() > 255) fail_internal("GifWriter: palette has more than 255 colours");
  int err = 0;
  s_->gif = EGifOpen(&s_->bytes, append_bytes, &err);
  if (!s_->gif) fail_internal(std::string("giflib: ") + GifErrorString(err));
  GifColorType colors[256] = {};
  for (size_t i = 0; i < palette_.colors().size(); ++i)
    colors[i] = {palette_.colors()[i][0], palette_.colors()[i][1], palette_.colors()[i][2]};
  ColorMapObject* map = GifMakeMapObject(256, colors);
  EGifSetGifVersion(s_->gif, true);
  int status = EGifPutScreenDesc(s_->gif, width, height, 8, 0, map);
  GifFreeMapObject(map);
  check_gif(status, s_->gif, "screen descriptor");
  // NETSCAPE2.0 application extension: loop forever.
  const GifByteType loop[3] = {1, 0, 0};
  check_gif(EGifPutExtensionLeader(s_->gif, APPLICATION_EXT_FUNC_CODE), s_->gif, "loop");
  check_gif(EGifPutExtensionBlock(s_->gif, 11, "NETSCAPE2.0"), s_->gif, "loop");
  check_gif(EGifPutExtensionBlock(s_->gif, 3, loop), s_->gif, "loop");
  check_gif(EGifPutExtensionTrailer(s_->gif), s_->gif, "loop");
}

GifWriter::~GifWriter() {
  if (s_->gif) {
    int err;
    EGifCloseFile(s_->gif, &err);
  }
}

void GifWriter::add_frame(const Image& frame, int delay_cs) {
  if (frame.width != width_ || frame.height != height_) fail_internal("GifWriter: frame size changed");
  std::vector<uint8_t> idx(size_t(width_) * height_);
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = palette_.index_of(&frame.rgb[3 * i]);
  // The changed rectangle (the whole frame for the first one; 1x1 if nothing changed).
  int x0 = 0, y0 = 0, x1 = width_, y1 = height_;
  const bool first = previous_.empty();
  if (!first) {
    x0 = width_, y0 = height_, x1 = 0, y1 = 0;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        if (idx[size_t(y) * width_ + x] != previous_[size_t(y) * width_ + x])
          x0 = std::min(x0, x), x1 = std::max(x1, x + 1), y0 = std::min(y0, y), y1 = std::max(y1, y + 1);
    if (x1 <= x0) x0 = y0 = 0, x1 = y1 = 1;
  }
  GraphicsControlBlock gcb{DISPOSE_DO_NOT, false, std::max(delay_cs, 0), first ? NO_TRANSPARENT_COLOR : kTransparent};
  GifByteType ext[4];
  EGifGCBToExtension(&gcb, ext);
  check_gif(EGifPutExtension(s_->gif, GRAPHICS_EXT_FUNC_CODE, 4, ext), s_->gif, "frame delay");
  check_gif(EGifPutImageDesc(s_->gif, x0, y0, x1 - x0, y1 - y0, false, nullptr), s_->gif, "frame");
  std::vector<GifPixelType> line(size_t(x1 - x0));
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      size_t i = size_t(y) * width_ + x;
      line[x - x0] = (!first && idx[i] == previous_[i]) ? kTransparent : idx[i];
    }
    check_gif(EGifPutLine(s_->gif, line.data(), x1 - x0), s_->gif, "frame pixels");
  }
  previous_ = std::move(idx);
  ++n_frames_;
}

std::string GifWriter::finish() {
  int err = 0;
  if (EGifCloseFile(s_->gif, &err) != GIF_OK) {
    s_->gif = nullptr;
    fail_internal(std::string("giflib: closing: ") + GifErrorString(err));
  }
  s_->gif = nullptr;
  return std::move(s_->bytes);
}

}  // namespace pcmdm::render
