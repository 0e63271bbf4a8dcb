#pragma once
// Two motions next to each other (`pcmdm render A B`): each drawn exactly as it would be alone
// (its own camera, colours, legend), the pictures pasted left and right. The animation runs both
// on one clock: frame i shows what each motion does at the same time, and the shorter one holds
// its last pose. Frame rates may differ (a 120 fps CMU file beside a 30 fps generation).
#include <string>

#include "render/render_motion.h"

namespace pcmdm::render {

Image render_side_by_side_still(const RenderInput& left, const RenderInput& right, const RenderOptions& opt);
void write_side_by_side_png(const std::string& path, const RenderInput& left, const RenderInput& right,
                            const RenderOptions& opt);
void write_side_by_side_gif(const std::string& path, const RenderInput& left, const RenderInput& right,
                            const RenderOptions& opt);
void write_side_by_side_mp4(const std::string& path, const RenderInput& left, const RenderInput& right,
                            const RenderOptions& opt);
// By extension: .png, .gif or .mp4.
void render_side_by_side_to_file(const std::string& path, const RenderInput& left, const RenderInput& right,
                                 const RenderOptions& opt);
// <base>.png, <base>.gif and (with ffmpeg and opt.write_mp4) <base>.mp4 in out_dir.
RenderReport render_side_by_side_outputs(const std::string& out_dir, const std::string& base, const RenderInput& left,
                                         const RenderInput& right, const RenderOptions& opt);

}  // namespace pcmdm::render
