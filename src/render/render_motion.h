#pragma once
// Pictures of a generated stream: the entry points used by `pcmdm render` and
// `pcmdm generate --render`.
//  - motion.png: on top, the whole stream in one picture (poses every few frames along the path,
//    each segment in its colour, earlier poses of a segment faded, the root path on the ground,
//    a legend with each prompt in its colour); below it a strip of frames sampled evenly, each
//    labelled with its time and its prompt (one file, so the overview and the sequence travel
//    together).
//  - motion.gif: the animation, real time, with the current prompt and a frame counter.
//  - motion.mp4: the same frames at full rate through ffmpeg, when ffmpeg is on PATH.
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/render_input.h"

namespace pcmdm::render {

struct RenderOptions {
  int image_width = 1000;  // motion.png
  int strip_panels = 10;   // frames in the strip (fewer if the motion is shorter); 0: no strip
  int strip_columns = 5;
  int gif_size = 320;      // motion.gif is gif_size x gif_size
  int gif_frame_step = 0;  // 0: every frame up to 30 fps, every 2nd up to 60, ...; x2 when following
  int video_size = 640;    // motion.mp4 (even)
  bool ground = true;      // false: plain background (used by tests)
  bool labels = true;      // false: no text, legend, timeline (used by tests)
  bool write_mp4 = true;   // render_outputs writes motion.mp4 when ffmpeg is available
};

Image render_overview(const RenderInput& in, const RenderOptions& opt);
Image render_strip(const RenderInput& in, const RenderOptions& opt);
Image render_still(const RenderInput& in, const RenderOptions& opt);  // overview above strip

// The animation's frames, `size` x `size`: which source frames are shown, and each picture.
class Animation {
 public:
  Animation(const RenderInput& in, const RenderOptions& opt, int size, int frame_step);
  ~Animation();
  int n_frames() const;
  int source_frame(int i) const;
  Image frame(int i) const;
  const Camera& camera(int i) const;    // the camera of shown frame i
  std::vector<int> gif_delays() const;  // 1/100 s, real time
  double fps() const;                   // frames shown per second

 private:
  struct Plan;
  std::unique_ptr<const Plan> plan_;
};

int default_gif_frame_step(double fps);
// Whether the animation's camera follows the root (a long path). Then every picture changes
// entirely, so the GIF shows every other frame by default to stay small.
bool camera_follows(const RenderInput& in);

void write_still_png(const std::string& path, const RenderInput& in, const RenderOptions& opt);
void write_gif(const std::string& path, const RenderInput& in, const RenderOptions& opt);
void write_mp4(const std::string& path, const RenderInput& in, const RenderOptions& opt);
// By extension: .png, .gif or .mp4 (BadInput otherwise).
void render_to_file(const std::string& path, const RenderInput& in, const RenderOptions& opt);

struct RenderReport {
  std::vector<std::string> written;  // paths, in the order written
  std::string note;                  // e.g. why motion.mp4 was not written; "" if nothing to say
};
// motion.png, motion.gif and (when ffmpeg is on PATH and opt.write_mp4) motion.mp4 in out_dir
// (<base>.png, ... for another base name).
RenderReport render_outputs(const std::string& out_dir, const RenderInput& in, const RenderOptions& opt,
                            const std::string& base = "motion");

}  // namespace pcmdm::render
