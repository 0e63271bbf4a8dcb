// The 3 + 6J features (docs/FEATURES.md; testvectors/README.md section 4, the authors'
// Globalvelandy): [root height, root planar velocity (2), 6D rotation of every joint], with the
// heading of frame 0 removed from the root orientation of every frame and from the velocities.
#include "motion/features.h"

#include <cctype>
#include <cmath>

#include "util/error.h"

namespace pcmdm {

namespace {

// The two ground-plane axes in increasing order: (x, y) for Z up, (x, z) for Y up.
std::array<int, 2> planar_axes(int up) {
  if (up == 2) return {0, 1};
  if (up == 1) return {0, 2};
  return {1, 2};
}

Vec3 unit_axis(int axis) {
  Vec3 v{0, 0, 0};
  v[axis] = 1;
  return v;
}

// Where Robust canonicalisation puts the body's forward vector: +Z for Y-up skeletons (the BVH
// convention), -Y for Z-up ones (the same direction after the usual Y-up -> Z-up quarter turn
// about X, and where an SMPL body faces at zero root yaw, so the reference heading agrees).
Vec3 canonical_forward(int up) { return up == 2 ? Vec3{0, -1, 0} : Vec3{0, 0, 1}; }

// Splits "LeftUpLeg", "UpperLeg_L", "left_hip", "LHipJoint" into lower-case words.
std::vector<std::string> name_words(const std::string& name) {
  std::vector<std::string> words;
  std::string cur;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      if (!cur.empty()) words.push_back(cur), cur.clear();
      continue;
    }
    const bool upper = std::isupper(static_cast<unsigned char>(c));
    const bool prev_lower = i > 0 && std::islower(static_cast<unsigned char>(name[i - 1]));
    const bool next_lower = i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
    const bool prev_upper = i > 0 && std::isupper(static_cast<unsigned char>(name[i - 1]));
    if (upper && !cur.empty() && (prev_lower || (prev_upper && next_lower))) words.push_back(cur), cur.clear();
    cur += char(std::tolower(static_cast<unsigned char>(c)));
  }
  if (!cur.empty()) words.push_back(cur);
  return words;
}

bool has_side(const std::string& name, bool left) {
  for (const std::string& w : name_words(name)) {
    if (left && (w == "l" || w == "left" || w.rfind("left", 0) == 0)) return true;
    if (!left && (w == "r" || w == "right" || w.rfind("right", 0) == 0)) return true;
  }
  return false;
}

bool has_part(const std::string& name, const std::vector<const char*>& parts) {
  std::string lower;
  for (char c : name) lower += char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* p : parts)
    if (lower.find(p) != std::string::npos) return true;
  return false;
}

// The first left and the first right joint whose names mention one of `parts`, or {-1, -1}.
std::pair<int, int> find_pair(const Skeleton& skeleton, const std::vector<const char*>& parts) {
  int left = -1, right = -1;
  for (int j = 0; j < skeleton.n_joints(); ++j) {
    const std::string& n = skeleton.names[j];
    if (!has_part(n, parts)) continue;
    const bool l = has_side(n, true), r = has_side(n, false);
    if (l && !r && left < 0) left = j;
    if (r && !l && right < 0) right = j;
  }
  return {left, right};
}

// The body's left-pointing vector at frame 0, from (in order of preference) the hips, the
// shoulders, or else the root's local +X (left in the usual rest pose facing +Z).
Vec3 body_left_vector(const Skeleton& skeleton, const Motion& motion) {
  const std::vector<Vec3> p = forward_kinematics(skeleton, motion.slice(0, 1));
  const Vec3 up = unit_axis(skeleton.up_axis);
  const std::vector<std::vector<const char*>> groups = {
      {"upleg", "upperleg", "thigh"}, {"hip"}, {"upperarm", "shoulder", "clavicle", "collar", "arm"}};
  for (const auto& parts : groups) {
    const auto [l, r] = find_pair(skeleton, parts);
    if (l < 0 || r < 0) continue;
    Vec3 across = sub(p[l], p[r]);
    across = sub(across, scale(up, dot(across, up)));
    if (norm(across) > 1e-9 * (1.0 + norm(p[l]))) return across;
  }
  return apply(motion.rotation(0, 0), {1, 0, 0});
}

}  // namespace

int feature_dim(int n_joints) { return 3 + 6 * n_joints; }

Mat3 canonical_heading(const Skeleton& skeleton, const Motion& motion, const FeatureOptions& opt) {
  const int up = skeleton.up_axis;
  const double quarter = opt.add_quarter_turn ? M_PI / 2 : 0.0;
  if (opt.heading == HeadingMode::None || motion.n_frames == 0) return axis_rotation(up, quarter);
  if (opt.heading == HeadingMode::Reference) {
    // The up component of frame 0's root axis-angle (not a true yaw), as the reference does.
    const Vec3 aa = matrix_to_axis_angle(motion.rotation(0, 0));
    Vec3 heading{0, 0, 0};
    heading[up] = aa[up] + quarter;
    return axis_angle_to_matrix(heading);
  }
  // Robust: the angle about the up axis from the canonical forward to the body's forward.
  const Vec3 up_vec = unit_axis(up);
  const Vec3 forward = cross(body_left_vector(skeleton, motion), up_vec);
  const Vec3 target = canonical_forward(up);
  const double yaw = std::atan2(dot(up_vec, cross(target, forward)), dot(target, forward));
  return axis_rotation(up, yaw + quarter);
}

Features motion_to_features(const Skeleton& skeleton, const Motion& motion, const FeatureOptions& opt) {
  const int J = skeleton.n_joints();
  if (motion.n_joints != J) fail_internal("motion_to_features: motion and skeleton joint counts differ");
  const int up = skeleton.up_axis;
  const auto plane = planar_axes(up);
  const double m = skeleton.metres_per_unit;
  const Mat3 inverse_heading = transpose(canonical_heading(skeleton, motion, opt));

  Features f;
  f.n_frames = motion.n_frames;
  f.dim = feature_dim(J);
  f.values.assign(size_t(f.n_frames) * f.dim, 0.0);
  for (int t = 0; t < motion.n_frames; ++t) {
    double* row = f.row(t);
    row[0] = motion.root_positions[t][up] * m;
    if (t > 0) {  // frame 0's velocity is 0
      Vec3 step = sub(motion.root_positions[t], motion.root_positions[t - 1]);
      step[up] = 0;
      const Vec3 v = apply(inverse_heading, step);
      row[1] = v[plane[0]] * m;
      row[2] = v[plane[1]] * m;
    }
    for (int j = 0; j < J; ++j) {
      const Mat3 r = j == 0 ? matmul(inverse_heading, motion.rotation(t, 0)) : motion.rotation(t, j);
      const Rot6d d = matrix_to_rotation_6d(r);
      std::copy(d.begin(), d.end(), row + 3 + 6 * j);
    }
  }
  return f;
}

Motion features_to_motion(const Skeleton& skeleton, const Features& features, double fps) {
  const int J = skeleton.n_joints();
  check_input(features.dim == feature_dim(J), "features",
              "dimension " + std::to_string(features.dim) + " does not fit a skeleton of " + std::to_string(J) +
                  " joints (expected " + std::to_string(feature_dim(J)) + ")");
  check_input(features.values.size() == size_t(features.n_frames) * features.dim, "features",
              "value count disagrees with frames x dimension");
  const int up = skeleton.up_axis;
  const auto plane = planar_axes(up);
  const double m = skeleton.metres_per_unit;
  Motion motion;
  motion.resize(features.n_frames, J);
  motion.fps = fps;
  double along0 = 0, along1 = 0;  // cumulative velocity after frame 0: the trajectory starts at 0
  for (int t = 0; t < features.n_frames; ++t) {
    const double* row = features.row(t);
    if (t > 0) along0 += row[1], along1 += row[2];
    Vec3& p = motion.root_positions[t];
    p[up] = row[0] / m;
    p[plane[0]] = along0 / m;
    p[plane[1]] = along1 / m;
    for (int j = 0; j < J; ++j) {
      Rot6d d;
      std::copy(row + 3 + 6 * j, row + 9 + 6 * j, d.begin());
      motion.rotation(t, j) = rotation_6d_to_matrix(d);
    }
  }
  return motion;
}

std::vector<Features> split_features(const Features& features, const std::vector<int>& n_frames) {
  int total = 0;
  for (int n : n_frames) {
    check_input(n >= 0, "split_features", "negative segment length");
    total += n;
  }
  check_input(
      total == features.n_frames, "split_features",
      "segment lengths sum to " + std::to_string(total) + " frames, the clip has " + std::to_string(features.n_frames));
  std::vector<Features> parts;
  int first = 0;
  for (int n : n_frames) {
    Features part;
    part.n_frames = n;
    part.dim = features.dim;
    part.values.assign(features.values.begin() + size_t(first) * features.dim,
                       features.values.begin() + size_t(first + n) * features.dim);
    parts.push_back(std::move(part));
    first += n;
  }
  return parts;
}

}  // namespace pcmdm
