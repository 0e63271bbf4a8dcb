#pragma once
// How a motion is looked at: the floor height, the viewing direction (an elevated 3/4 view that
// sees the body's front and spreads a long path across the picture) and cameras that either stay
// fixed on the motion's bounding box or follow the smoothed root when the path is long.
#include <vector>

#include "render/camera.h"
#include "render/known_skeletons.h"
#include "render/render_input.h"

namespace pcmdm::render {

struct MotionView {
  SkeletonStyle skeleton;
  double floor = 0;  // lowest joint height over the whole motion
  double azimuth = 0, elevation = 0;
  double y_lo = 0, y_hi = 0;  // joint height range
  std::vector<P3> root_path;  // root (joint 0) per frame
};

MotionView make_motion_view(const RenderInput& in, double elevation_deg = 22.0);
std::vector<P3> frame_joints(const RenderInput& in, int frame);
// Ground points below the figure (feet, root) so that shadows and contacts stay in the picture.
std::vector<P3> framing_points(const RenderInput& in, const MotionView& view, int frame);

// One camera per entry of `frames`, all looking from the view's direction. With `follow`, each
// camera keeps the same offset from a target that moves with the root smoothed over
// `smooth_seconds`; otherwise all are the same, aimed at the whole motion's bounding box.
// f/cx/cy are fitted so every framing point of every frame lies inside the rectangle.
struct CameraTrack {
  std::vector<Camera> cameras;
  std::vector<P3> targets;    // the point each camera looks at
  double content_aspect = 1;  // height / width of the framed content
};
CameraTrack plan_cameras(const RenderInput& in, const MotionView& view, const std::vector<int>& frames, bool follow,
                         double smooth_seconds, double x0, double y0, double x1, double y1, double margin);

// Whether the root travels far enough that a fixed camera would make the figure small.
bool path_is_long(const MotionView& view, double threshold_m = 2.5);

}  // namespace pcmdm::render
