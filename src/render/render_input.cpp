#include "render/render_input.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "util/error.h"

namespace pcmdm::render {

std::array<double, 3> RenderInput::joint(int frame, int j) const {
  const float* p = &joints[(size_t(frame) * n_joints + j) * 3];
  return {p[0], p[1], p[2]};
}

void RenderInput::validate(const std::string& where) const {
  check_input(n_frames >= 1 && n_joints >= 1, where, "motion has no frames or no joints");
  check_input(joints.size() == size_t(n_frames) * n_joints * 3, where,
              "expected " + std::to_string(size_t(n_frames) * n_joints * 3) + " joint values, found " +
                  std::to_string(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i)
    if (!std::isfinite(joints[i]))
      fail_input(where, "joint position is not finite (NaN or inf) at frame " + std::to_string(i / 3 / n_joints) +
                            ", joint " + std::to_string(i / 3 % n_joints));
  check_input(std::isfinite(fps) && fps > 0 && fps <= 1000, where, "fps must be in (0, 1000]");
  if (!parents.empty()) {
    check_input(int(parents.size()) == n_joints, where,
                "parents lists " + std::to_string(parents.size()) + " joints, motion has " + std::to_string(n_joints));
    for (int j = 0; j < n_joints; ++j)
      check_input(parents[j] >= -1 && parents[j] < n_joints && parents[j] != j, where,
                  "parent of joint " + std::to_string(j) + " is out of range");
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    const SegmentLabel& s = segments[i];
    check_input(s.first_frame >= 0 && s.n_frames >= 0 && s.first_frame + s.n_frames <= n_frames, where,
                "segment " + std::to_string(i) + " (frames " + std::to_string(s.first_frame) + ".." +
                    std::to_string(s.first_frame + s.n_frames) + ") is outside the motion's " +
                    std::to_string(n_frames) + " frames");
  }
}

int RenderInput::segment_of(int frame) const {
  int best = 0;
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].first_frame <= frame) best = int(i);
  return best;
}

static std::string shape_string(const std::vector<int64_t>& shape) {
  std::ostringstream s;
  s << "(";
  for (size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  s << (shape.size() == 1 ? ",)" : ")");
  return s.str();
}

RenderInput render_input_from_array(const std::vector<int64_t>& shape, std::vector<float> values,
                                    const std::string& where) {
  check_input(shape.size() == 3 && shape[2] == 3 && shape[0] >= 1 && shape[1] >= 1, where,
              "expected joint positions of shape (frames, joints, 3), found " + shape_string(shape));
  RenderInput in;
  in.n_frames = int(shape[0]);
  in.n_joints = int(shape[1]);
  in.joints = std::move(values);
  in.validate(where);
  return in;
}

void apply_segments_json(const std::string& json_text, const std::string& where, RenderInput& in) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    fail_input(where, std::string("invalid JSON: ") + e.what());
  }
  check_input(j.is_object(), where, "expected a JSON object");
  try {
    if (j.contains("fps")) in.fps = j.at("fps").get<double>();
    if (j.contains("parents")) in.parents = j.at("parents").get<std::vector<int>>();
    if (j.contains("segments")) {
      in.segments.clear();
      for (const auto& s : j.at("segments"))
        in.segments.push_back(
            {s.value("text", std::string()), s.at("first_frame").get<int>(), s.at("n_frames").get<int>()});
    }
    std::string caption;
    if (j.contains("sampler")) caption += j.at("sampler").get<std::string>() + " sampler";
    if (j.contains("steps"))
      caption += (caption.empty() ? "" : ", ") + std::to_string(j.at("steps").get<int>()) + " steps";
    if (j.contains("seed"))
      caption += (caption.empty() ? "seed " : ", seed ") + std::to_string(j.at("seed").get<long long>());
    if (!caption.empty()) in.caption = caption;
  } catch (const nlohmann::json::exception& e) {
    fail_input(where, std::string("unexpected value: ") + e.what());
  }
}

}  // namespace pcmdm::render
