#pragma once
// What the renderer draws: joint positions of a stream (T x J x 3, metres, Y-up), the skeleton's
// parents, the frame rate and the prompt of each segment. Built by `pcmdm generate` directly or
// read back from an OUT_DIR (joints.npy + segments.json) by `pcmdm render`.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcmdm::render {

struct SegmentLabel {
  std::string text;
  int first_frame = 0;
  int n_frames = 0;
};

struct RenderInput {
  std::vector<float> joints;  // [(frame * n_joints + joint) * 3 + axis]
  int n_frames = 0, n_joints = 0;
  std::vector<int> parents;  // empty: known parents by joint count, else joints only
  double fps = 30.0;
  std::vector<SegmentLabel> segments;  // empty: the whole motion is one unlabelled segment
  std::string caption;                 // optional line under the legend (sampler, steps, seed)

  std::array<double, 3> joint(int frame, int j) const;
  // Throws BadInput naming `where` for empty or non-finite joints, bad parents, a bad fps or
  // segments outside [0, n_frames).
  void validate(const std::string& where) const;
  // The segment a frame belongs to (the last one starting at or before it); 0 if none.
  int segment_of(int frame) const;
};

// Joints from an array of `shape` (must be T x J x 3 with T, J >= 1, all finite).
RenderInput render_input_from_array(const std::vector<int64_t>& shape, std::vector<float> values,
                                    const std::string& where);
// Reads "fps", "segments" [{"text", "first_frame", "n_frames"}], "parents" and, for the caption,
// "sampler", "steps", "seed" from a segments.json text into `in`. Missing keys keep defaults.
void apply_segments_json(const std::string& json_text, const std::string& where, RenderInput& in);

}  // namespace pcmdm::render
