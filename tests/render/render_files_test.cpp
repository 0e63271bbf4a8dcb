// The files: GIF frames and delays read back with giflib, PNG decoded with libpng, mp4 via ffmpeg,
// atomic writes that leave nothing else behind.
#include <gif_lib.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "render/gif_file.h"
#include "render/png_file.h"
#include "render/render_motion.h"
#include "render/video_file.h"
#include "render_test_motions.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm::render {
namespace {

namespace fs = std::filesystem;

TEST(GifDelays, ThirtyFpsAccumulatesHundredthsWithoutDrift) {
  EXPECT_EQ(gif_delays(10, 30, 1), (std::vector<int>{3, 4, 3, 3, 4, 3, 3, 4, 3, 3}));
  auto d = gif_delays(300, 30, 1);  // 10 s
  int total = 0;
  for (int x : d) total += x;
  EXPECT_EQ(total, 1000);
  EXPECT_EQ(gif_delays(3, 20, 1), (std::vector<int>{5, 5, 5}));
  EXPECT_EQ(gif_delays(4, 60, 2), (std::vector<int>{3, 4, 3, 3}));
  EXPECT_EQ(default_gif_frame_step(20), 1);
  EXPECT_EQ(default_gif_frame_step(30), 1);
  EXPECT_EQ(default_gif_frame_step(60), 2);
  EXPECT_EQ(default_gif_frame_step(120), 4);
}

struct DecodedGif {
  int width = 0, height = 0;
  std::vector<int> delays;
  std::vector<Image> frames;  // composited as a viewer shows them
};

DecodedGif decode_gif(const std::string& path) {
  int err = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &err);
  EXPECT_NE(gif, nullptr);
  DecodedGif out;
  if (!gif) return out;
  EXPECT_EQ(DGifSlurp(gif), GIF_OK);
  out.width = gif->SWidth, out.height = gif->SHeight;
  Image canvas(out.width, out.height, {0, 0, 0});
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock gcb;
    EXPECT_EQ(DGifSavedExtensionToGCB(gif, i, &gcb), GIF_OK);
    out.delays.push_back(gcb.DelayTime);
    const SavedImage& im = gif->SavedImages[i];
    const ColorMapObject* map = im.ImageDesc.ColorMap ? im.ImageDesc.ColorMap : gif->SColorMap;
    for (int y = 0; y < im.ImageDesc.Height; ++y)
      for (int x = 0; x < im.ImageDesc.Width; ++x) {
        int idx = im.RasterBits[y * im.ImageDesc.Width + x];
        if (idx == gcb.TransparentColor) continue;
        const GifColorType& c = map->Colors[idx];
        canvas.set(im.ImageDesc.Left + x, im.ImageDesc.Top + y, {float(c.Red), float(c.Green), float(c.Blue)});
      }
    out.frames.push_back(canvas);
  }
  DGifCloseFile(gif, &err);
  return out;
}

double mean_abs_difference(const Image& a, const Image& b) {
  double s = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) s += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return s / a.rgb.size();
}

TEST(GifFile, HasOneFramePerSourceFrameWithRealTimeDelaysAndTheRenderedPictures) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-gif");
  RenderInput in = testing::plus_figure(40, 0.03);
  in.segments = {{"walk forward", 0, 25}, {"stop", 25, 15}};
  RenderOptions opt;
  opt.gif_size = 160;
  write_gif(dir + "/a.gif", in, opt);
  DecodedGif g = decode_gif(dir + "/a.gif");
  EXPECT_EQ(g.width, 160);
  EXPECT_EQ(g.height, 160);
  ASSERT_EQ(g.frames.size(), 40u);
  EXPECT_EQ(g.delays, gif_delays(40, 30, 1));
  Animation anim(in, opt, 160, 1);
  for (int i : {0, 13, 39}) EXPECT_LT(mean_abs_difference(g.frames[i], anim.frame(i)), 3.0) << "frame " << i;
}

TEST(GifFile, SixtyFpsShowsEverySecondFrame) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-gif60");
  RenderInput in = testing::plus_figure(60, 0.0, 60.0);
  RenderOptions opt;
  opt.gif_size = 96;
  write_gif(dir + "/b.gif", in, opt);
  DecodedGif g = decode_gif(dir + "/b.gif");
  ASSERT_EQ(g.frames.size(), 30u);
  int total = 0;
  for (int d : g.delays) total += d;
  EXPECT_EQ(total, 100);  // 60 frames at 60 fps: one second
}

TEST(PngFile, DecodesWithLibpngToTheRenderedPicture) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-png");
  RenderInput in = testing::plus_figure(20, 0.05);
  in.segments = {{"walk", 0, 20}};
  RenderOptions opt;
  opt.image_width = 400;
  opt.strip_panels = 4;
  opt.strip_columns = 4;
  write_still_png(dir + "/m.png", in, opt);
  Image expected = render_still(in, opt);
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&image, (dir + "/m.png").c_str()));
  EXPECT_EQ(int(image.width), 400);
  EXPECT_EQ(int(image.height), expected.height);
  EXPECT_GT(expected.height, 400 / 4);  // overview plus one row of panels
  image.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(image));
  ASSERT_TRUE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(pixels, expected.rgb);
}

TEST(RenderOutputs, WritesPngAndGifAtomicallyAndExplainsAMissingMp4) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-out");
  for (auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  RenderInput in = testing::plus_figure(12, 0.02);
  RenderOptions opt;
  opt.gif_size = 64;
  opt.image_width = 300;
  opt.video_size = 64;
  RenderReport r = render_outputs(dir, in, opt);
  std::vector<std::string> names;
  for (auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  if (ffmpeg_available()) {
    EXPECT_EQ(names, (std::vector<std::string>{"motion.gif", "motion.mp4", "motion.png"}));
    EXPECT_EQ(r.written.size(), 3u);
  } else {
    EXPECT_EQ(names, (std::vector<std::string>{"motion.gif", "motion.png"}));
    EXPECT_NE(r.note.find("ffmpeg"), std::string::npos);
  }
}

TEST(RenderOutputs, Mp4NeedsFfmpegAndOtherwiseStartsWithAnMp4Box) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-mp4");
  RenderInput in = testing::plus_figure(8, 0.02);
  RenderOptions opt;
  opt.video_size = 64;
  if (!ffmpeg_available()) {
    try {
      render_to_file(dir + "/v.mp4", in, opt);
      FAIL() << "expected an error without ffmpeg";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(dir + "/v.mp4"));
    return;
  }
  render_to_file(dir + "/v.mp4", in, opt);
  std::ifstream f(dir + "/v.mp4", std::ios::binary);
  char head[8] = {};
  f.read(head, 8);
  EXPECT_EQ(std::string(head + 4, 4), "ftyp");
}

TEST(RenderOutputs, UnknownExtensionIsABadInput) {
  RenderInput in = testing::plus_figure(2, 0.0);
  try {
    render_to_file("/tmp/x.jpg", in, RenderOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find(".jpg"), std::string::npos);
  }
}

}  // namespace
}  // namespace pcmdm::render
