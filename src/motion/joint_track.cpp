#include "motion/joint_track.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace pcmdm {

JointTrack JointTrack::from_float(const std::vector<float>& values, int n_frames, int n_joints) {
  if (values.size() != size_t(n_frames) * n_joints * 3) fail_internal("JointTrack: size mismatch");
  JointTrack t;
  t.n_frames = n_frames, t.n_joints = n_joints;
  t.xyz.assign(values.begin(), values.end());
  return t;
}

JointTrack joint_track(const Skeleton& skeleton, const Motion& motion) {
  JointTrack t;
  t.n_frames = motion.n_frames, t.n_joints = motion.n_joints;
  const std::vector<Vec3> p = forward_kinematics(skeleton, motion);
  t.xyz.reserve(p.size() * 3);
  for (const Vec3& v : p)
    for (double c : v) t.xyz.push_back(c * skeleton.metres_per_unit);
  return t;
}

double body_motion(const JointTrack& track, int first, int count) {
  std::vector<int> joints;
  for (int j = 1; j < track.n_joints; ++j) joints.push_back(j);
  return body_motion(track, first, count, joints);
}

double body_motion(const JointTrack& track, int first, int count, const std::vector<int>& joints) {
  if (first < 0 || count < 0 || first + count > track.n_frames) fail_internal("body_motion: frames outside the track");
  for (int j : joints)
    if (j < 0 || j >= track.n_joints) fail_internal("body_motion: joint outside the track");
  if (count < 2 || joints.empty()) return 0.0;
  double sum = 0;
  for (int j : joints) sum += joint_motion(track, first, count, j);
  return sum / double(joints.size());
}

double joint_motion(const JointTrack& track, int first, int count, int joint) {
  if (first < 0 || count < 0 || first + count > track.n_frames) fail_internal("joint_motion: frames outside the track");
  if (joint < 0 || joint >= track.n_joints) fail_internal("joint_motion: joint outside the track");
  if (count < 2) return 0.0;
  double mean[3] = {0, 0, 0}, sq = 0;
  for (int t = first; t < first + count; ++t)
    for (int d = 0; d < 3; ++d) mean[d] += (track.at(t, joint)[d] - track.at(t, 0)[d]) / count;
  for (int t = first; t < first + count; ++t)
    for (int d = 0; d < 3; ++d) {
      const double e = track.at(t, joint)[d] - track.at(t, 0)[d] - mean[d];
      sq += e * e;
    }
  return std::sqrt(sq / count);
}

double largest_joint_motion(const JointTrack& track, int first, int count) {
  double most = 0;
  for (int j = 1; j < track.n_joints; ++j) most = std::max(most, joint_motion(track, first, count, j));
  return most;
}

int settled_peak_frame(const JointTrack& track, int first, int count, double min_depth, double settle) {
  auto apart = [&](int t, int u) {  // the largest distance between two frames' root-relative joints
    double most = 0;
    for (int j = 1; j < track.n_joints; ++j) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double a = track.at(t, j)[k] - track.at(t, 0)[k], b = track.at(u, j)[k] - track.at(u, 0)[k];
        d2 += (a - b) * (a - b);
      }
      most = std::max(most, std::sqrt(d2));
    }
    return most;
  };
  if (count < 3) return -1;
  const int last = first + count - 1;
  int peak = 0;
  double depth = 0;
  for (int t = 0; t < count; ++t)
    if (const double d = std::min(apart(first + t, first), apart(first + t, last)); d > depth) depth = d, peak = t;
  if (depth < min_depth || apart(first, last) > settle * depth) return -1;
  return peak;
}

}  // namespace pcmdm
