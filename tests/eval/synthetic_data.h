#pragma once
// A small synthetic data set for the evaluation tests: a 5-joint body doing 6 actions at 2 speeds
// (12 distinct instructions, each with two phrasings), clips and two-segment pairs in train and
// test splits, features computed by the real feature code.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "data/windows.h"
#include "motion/features.h"
#include "motion/rotation.h"

namespace pcmdm::testing {

inline Skeleton five_joint_body() {
  Skeleton s;
  s.names = {"Hips", "LeftUpLeg", "RightUpLeg", "Head", "LeftArm"};  // a toy body: the head on the hips
  s.parents = {-1, 0, 0, 0, 3};
  s.offsets = {{0, 0, 0}, {0.1, -0.1, 0}, {-0.1, -0.1, 0}, {0, 0.3, 0}, {0.2, 0.1, 0}};
  s.end_sites = {{0, 0, 0}, {0, -0.4, 0}, {0, -0.4, 0}, {0, 0, 0}, {0.3, 0, 0}};
  s.has_end_site = {false, true, true, false, true};
  s.up_axis = 1;
  s.metres_per_unit = 1.0;
  return s;
}

inline const std::vector<std::string>& synthetic_actions() {
  static const std::vector<std::string> a = {"walk forward",   "turn around", "jump up",
                                             "wave left hand", "crouch down", "kick right leg"};
  return a;
}

// Action `a` at angular speed `omega` (rad/s), n frames at 30 fps, random phase and amplitude.
inline Motion synthetic_motion(int a, double omega, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.8, 1.2), phase(0, 6.28);
  const double amp = u(rng), ph = phase(rng), yaw0 = phase(rng);
  Motion m;
  m.fps = 30;
  m.resize(n, 5);
  for (int f = 0; f < n; ++f) {
    const double t = f / 30.0, w = std::sin(omega * t + ph);
    for (int j = 0; j < 5; ++j) m.rotation(f, j) = identity3();
    double yaw = yaw0, height = 1.0;
    Vec3 root{0, 0, 0};
    switch (a) {
      case 0:
        root[2] = 0.04 * omega * f * amp, m.rotation(f, 1) = axis_rotation(0, 0.6 * amp * w);
        break;
      case 1:
        yaw += 0.5 * omega * t * amp;
        break;
      case 2:
        height += 0.3 * amp * std::abs(w);
        break;
      case 3:
        m.rotation(f, 4) = axis_rotation(2, 1.0 + 0.8 * amp * w);
        break;
      case 4:
        height -= 0.3 * amp * (1 - std::cos(omega * t)) / 2,
            m.rotation(f, 3) = axis_rotation(0, 0.5 * amp * (1 - std::cos(omega * t)) / 2);
        break;
      case 5:
        m.rotation(f, 2) = axis_rotation(0, -1.2 * amp * std::max(0.0, w));
        break;
    }
    m.rotation(f, 0) = axis_rotation(1, yaw);
    root[1] = height;
    m.root_positions[f] = root;
  }
  return m;
}

// clips_per_text train clips and test_clips test clips per instruction; pairs likewise (both
// segments of a pair carry the same instruction: a pair is cut from one motion).
inline Dataset synthetic_dataset(int clips_per_text = 6, int test_clips = 3, int pairs_per_text = 3, int test_pairs = 2,
                                 uint64_t seed = 1) {
  Dataset d;
  d.name = "synthetic";
  d.fps = 30;
  d.skeleton = five_joint_body();
  d.feature_options = {HeadingMode::Robust, false};
  d.dim = feature_dim(5);
  d.min_len = 15;
  d.max_len = 40;
  d.eval_split = Split::Test;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> clip_len(20, 40), seg_len(16, 30);
  const std::vector<std::pair<std::string, double>> speeds = {{"slowly", 2.0}, {"quickly", 6.0}};
  for (int a = 0; a < int(synthetic_actions().size()); ++a)
    for (const auto& [speed, omega] : speeds) {
      const std::string act = synthetic_actions()[a];
      const std::vector<std::string> texts = {act + " " + speed, speed + " " + act};
      for (int k = 0; k < clips_per_text + test_clips; ++k) {
        const int n = clip_len(rng);
        const Split split = k < clips_per_text ? Split::Train : Split::Test;
        const std::string source = act + "_" + speed + "_clip" + std::to_string(k);
        d.clips.push_back(make_sample(d.skeleton, synthetic_motion(a, omega, n, rng), 0, {Segment{n, texts}},
                                      d.feature_options, source, split));
      }
      for (int k = 0; k < pairs_per_text + test_pairs; ++k) {
        const int n1 = seg_len(rng), n2 = seg_len(rng);
        const Split split = k < pairs_per_text ? Split::Train : Split::Test;
        const std::string source = act + "_" + speed + "_pair" + std::to_string(k);
        d.pairs.push_back(make_sample(d.skeleton, synthetic_motion(a, omega, n1 + n2, rng), 0,
                                      {Segment{n1, texts}, Segment{n2, texts}}, d.feature_options, source, split));
      }
    }
  compute_normalisation(d);
  return d;
}

}  // namespace pcmdm::testing
