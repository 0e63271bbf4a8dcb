#pragma once
// The 3D scene: a sky gradient, a ground plane at the motion's floor with a grid in perspective
// (ray-cast per pixel, anti-aliased from the pixel's footprint on the ground, faded out around
// the region of interest), soft contact shadows, the root path on the ground and stick figures
// drawn far-to-near with outlined, depth-scaled bones.
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/known_skeletons.h"

namespace pcmdm::render {

struct SceneStyle {
  Color sky_top = hex_color(0xf7f8fa), sky_bottom = hex_color(0xe6e9ee);
  Color ground = hex_color(0xdde1e6), grid = hex_color(0xaab1bb);
  double grid_spacing = 0.5;  // metres
  double grid_line_width = 0.015;
};

struct GroundRegion {
  double height = 0;  // y of the floor
  double centre_x = 0, centre_z = 0;
  double radius = 3;  // the grid fades out towards this distance from the centre
};

struct FigureStyle {
  Color color;
  double bone_radius = 0.022, joint_radius = 0.028, head_radius = 0.085;  // metres
  bool outline = true;
};

// The segment colours (cycled): distinct, readable on the light background.
Color segment_color(int segment);

void draw_sky(Image& img, const SceneStyle& style);
void draw_ground(Image& img, const Camera& cam, const GroundRegion& ground, const SceneStyle& style);

// The floor seen by cameras that differ only by a move along the ground (a fixed camera, or one
// following the root): the rays are cast once, and each frame only evaluates the grid and the
// fade at the same hit points shifted by the camera's move.
class FloorView {
 public:
  FloorView(const Camera& cam, double floor, int width, int height, const SceneStyle& style);
  void draw(Image& img, const Camera& cam, const GroundRegion& ground) const;

 private:
  struct Pixel {
    int x, y;
    float off_x, off_z;  // hit point minus the camera's eye, on the floor
    // Grid lines across x and z: half reach (line + footprint) / footprint, 1 / footprint, and
    // the strength (thin lines fade with their footprint, and out entirely before moire).
    float reach_x, inv_fp_x, strength_x, reach_z, inv_fp_z, strength_z;
  };
  std::vector<Pixel> pixels_;
  SceneStyle style_;
};
void draw_contact_shadow(Image& img, const Camera& cam, const P3& centre, double floor, double radius, float strength);
void draw_ground_path(Image& img, const Camera& cam, const std::vector<P3>& points, double floor,
                      const std::vector<Color>& colors, double width_px);
void draw_figure(Image& img, const Camera& cam, const std::vector<P3>& joints, const SkeletonStyle& skeleton,
                 const FigureStyle& style);

}  // namespace pcmdm::render
