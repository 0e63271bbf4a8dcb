// Issue 4's acceptance check on a real trained model (the shipped models/default): on the same
// prompt streams and seeds, compositional sampling joins segments more smoothly than past
// inpainting, which joins them more smoothly than independent sampling (Transition Distance,
// docs/EVALUATION.md; the paper's Table 2 ordering).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "eval/metrics.h"
#include "model/motion_model.h"
#include "sampling/stream_generator.h"

namespace pcmdm {
namespace {

double mean_transition_distance(MotionModel& model, const std::string& sampler,
                                const std::vector<std::vector<Prompt>>& streams) {
  double sum = 0;
  int count = 0;
  for (size_t s = 0; s < streams.size(); ++s) {
    GenerationOptions options;
    options.sampler = sampler;
    options.steps = 20;
    options.seed = 100 + s;
    const GeneratedMotion g = generate_stream(model, streams[s], options);
    const int n_frames = int(g.first_frames.back() + g.n_frames.back());
    const int n_joints = int(g.joints.size() / (size_t(n_frames) * 3));
    for (double td : transition_distances(JointTrack::from_float(g.joints, n_frames, n_joints), g.first_frames)) {
      sum += td;
      ++count;
    }
  }
  return sum / count;
}

TEST(TransitionDistance, CompositionalBelowInpaintingBelowIndependentOnTheShippedModel) {
  const std::string dir = std::string(PCMDM_SOURCE_DIR) + "/models/default";
  if (!std::filesystem::exists(dir + "/model.json")) GTEST_SKIP() << "no shipped model in " << dir;
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  const std::vector<std::vector<Prompt>> streams = {
      {{"walk happily", 2}, {"wave right hand", 2}, {"bow", 2}},
      {{"run", 2}, {"kick", 2}, {"walk sadly", 2}},
      {{"punch", 2}, {"turn", 2}, {"dance", 2}},
      {{"walk forward", 2}, {"raise both hands", 2}, {"walk backward", 2}},
      {{"slash with a sword", 2}, {"walk proudly", 2}, {"throw", 2}},
      {{"dash", 2}, {"bow", 2}, {"wave both hands", 2}},
  };
  std::map<std::string, double> td;
  for (const char* sampler : {"independent", "inpainting", "compositional"})
    td[sampler] = mean_transition_distance(model, sampler, streams);
  RecordProperty("td_independent", std::to_string(td["independent"]));
  RecordProperty("td_inpainting", std::to_string(td["inpainting"]));
  RecordProperty("td_compositional", std::to_string(td["compositional"]));
  std::cout << "mean Transition Distance (m): independent " << td["independent"] << ", inpainting " << td["inpainting"]
            << ", compositional " << td["compositional"] << "\n";
  EXPECT_LT(td["compositional"], td["inpainting"]);
  EXPECT_LT(td["inpainting"], td["independent"]);
}

}  // namespace
}  // namespace pcmdm
