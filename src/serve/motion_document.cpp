#include "serve/motion_document.h"

#include <cmath>

#include "sampling/segment_windows.h"
#include "util/error.h"

namespace pcmdm {

GeneratedMotion motion_from_canvas(const MotionModel& model, const torch::Tensor& canvas,
                                   const std::vector<Prompt>& prompts, const std::vector<int>& n_frames) {
  GeneratedMotion g;
  g.prompts = prompts;
  g.n_frames = n_frames;
  int at = 0;
  for (int n : n_frames) {
    g.first_frames.push_back(at), at += n;
    g.windows.push_back(int(window_lengths(n, model.max_frames).size()));
  }
  if (at != canvas.size(0)) fail_internal("motion_from_canvas: segments do not cover the canvas");
  static_cast<DecodedMotion&>(g) = decode_canvas(model, canvas);
  return g;
}

nlohmann::json motion_json(const GeneratedMotion& g) {
  nlohmann::json j;
  const int T = g.motion.n_frames, J = g.motion.n_joints;
  j["fps"] = g.fps;
  j["n_frames"] = T;
  j["n_joints"] = J;
  j["joint_names"] = g.skeleton.names;
  j["parents"] = g.skeleton.parents;
  j["segments"] = nlohmann::json::array();
  for (size_t i = 0; i < g.prompts.size(); ++i)
    j["segments"].push_back({{"text", g.prompts[i].text},
                             {"seconds", g.prompts[i].seconds},
                             {"first_frame", g.first_frames[i]},
                             {"n_frames", g.n_frames[i]}});
  for (size_t i = 0; i < g.windows.size() && i < g.prompts.size(); ++i)
    j["segments"][i]["windows"] = g.windows[i];      // windows of the trained length it took
  if (!g.notices.empty()) j["notices"] = g.notices;  // how everyday words were read
  nlohmann::json frames = nlohmann::json::array();
  for (int t = 0; t < T; ++t) {
    nlohmann::json frame = nlohmann::json::array();
    for (int k = 0; k < J; ++k) {
      const float* p = &g.joints[(size_t(t) * J + k) * 3];
      // 0.1 mm is far below what a viewer shows, and keeps the numbers short.
      frame.push_back({std::round(p[0] * 1e4) / 1e4, std::round(p[1] * 1e4) / 1e4, std::round(p[2] * 1e4) / 1e4});
    }
    frames.push_back(std::move(frame));
  }
  j["joints"] = std::move(frames);
  return j;
}

std::string dump_json(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace pcmdm
