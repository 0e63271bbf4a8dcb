#include "eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <unordered_map>

#include "motion/rotation.h"
#include "util/error.h"

namespace pcmdm {
namespace {

torch::Tensor as_double_cpu(const torch::Tensor& t) { return t.detach().to(torch::kCPU, torch::kFloat64).contiguous(); }

void check_rows(const torch::Tensor& t, const char* what) {
  if (t.dim() != 2 || t.size(0) < 1) fail_internal(std::string(what) + ": expected a non-empty [N, E] tensor");
}

torch::Tensor covariance(const torch::Tensor& x) {  // unbiased, as np.cov(rowvar=False)
  const torch::Tensor centred = x - x.mean(0, /*keepdim=*/true);
  return centred.t().matmul(centred) / double(std::max<int64_t>(x.size(0) - 1, 1));
}

// S^{1/2} of a symmetric positive semi-definite matrix (negative rounding noise clipped to 0).
torch::Tensor symmetric_sqrt(const torch::Tensor& s) {
  auto [values, vectors] = torch::linalg::eigh(0.5 * (s + s.t()), "L");
  return vectors.matmul(torch::diag(values.clamp_min(0).sqrt())).matmul(vectors.t());
}

// Fisher-Yates with mt19937_64 (standardised), so a seed gives the same pairs everywhere.
std::vector<int64_t> permutation(int64_t n, std::mt19937_64& rng) {
  std::vector<int64_t> p(n);
  std::iota(p.begin(), p.end(), 0);
  for (int64_t i = n - 1; i > 0; --i) std::swap(p[i], p[int64_t(rng() % uint64_t(i + 1))]);
  return p;
}

}  // namespace

double frechet_distance(const torch::Tensor& mu1, const torch::Tensor& cov1, const torch::Tensor& mu2,
                        const torch::Tensor& cov2) {
  const torch::Tensor m1 = as_double_cpu(mu1), m2 = as_double_cpu(mu2);
  const torch::Tensor s1 = as_double_cpu(cov1), s2 = as_double_cpu(cov2);
  const torch::Tensor s1_half = symmetric_sqrt(s1);
  const torch::Tensor inner = s1_half.matmul(s2).matmul(s1_half);  // similar to S1 S2: same eigenvalues
  const torch::Tensor eig = torch::linalg::eigvalsh(0.5 * (inner + inner.t()), "L");
  const double tr_sqrt = eig.clamp_min(0).sqrt().sum().item<double>();
  const double mean_term = (m1 - m2).pow(2).sum().item<double>();
  return mean_term + s1.trace().item<double>() + s2.trace().item<double>() - 2.0 * tr_sqrt;
}

double frechet_distance(const torch::Tensor& a, const torch::Tensor& b) {
  check_rows(a, "frechet_distance"), check_rows(b, "frechet_distance");
  const torch::Tensor x = as_double_cpu(a), y = as_double_cpu(b);
  return frechet_distance(x.mean(0), covariance(x), y.mean(0), covariance(y));
}

std::vector<double> r_precision(const torch::Tensor& motion, const torch::Tensor& text, int pool_size, int top_k,
                                const std::vector<std::string>& text_keys) {
  check_rows(motion, "r_precision"), check_rows(text, "r_precision");
  const int64_t n = motion.size(0);
  if (text.size(0) != n || (!text_keys.empty() && int64_t(text_keys.size()) != n))
    fail_internal("r_precision: motion, text and key counts differ");
  const torch::Tensor m = as_double_cpu(motion), t = as_double_cpu(text);
  const int64_t pool = std::min<int64_t>(pool_size, n);
  const int64_t pools = n / pool;
  std::vector<double> hits(top_k, 0.0);
  for (int64_t p = 0; p < pools; ++p) {
    const int64_t begin = p * pool;
    const torch::Tensor dist = torch::cdist(m.slice(0, begin, begin + pool), t.slice(0, begin, begin + pool));
    const auto d = dist.accessor<double, 2>();
    // One candidate per distinct key: its first row in the pool.
    std::vector<int64_t> representative(pool);
    std::unordered_map<std::string, int64_t> first_of;
    for (int64_t i = 0; i < pool; ++i) {
      const std::string key = text_keys.empty() ? std::to_string(i) : text_keys[begin + i];
      representative[i] = first_of.emplace(key, i).first->second;
    }
    std::vector<int64_t> candidates;
    for (int64_t i = 0; i < pool; ++i)
      if (representative[i] == i) candidates.push_back(i);
    for (int64_t i = 0; i < pool; ++i) {
      const double own = d[i][representative[i]];
      int rank = 1;
      for (int64_t c : candidates)
        if (c != representative[i] && d[i][c] < own) ++rank;
      for (int k = 0; k < top_k; ++k)
        if (rank <= k + 1) hits[k] += 1;
    }
  }
  for (double& h : hits) h /= double(pools * pool);
  return hits;
}

double multimodal_distance(const torch::Tensor& motion, const torch::Tensor& text) {
  check_rows(motion, "multimodal_distance"), check_rows(text, "multimodal_distance");
  if (motion.sizes() != text.sizes()) fail_internal("multimodal_distance: shapes differ");
  return (as_double_cpu(motion) - as_double_cpu(text)).norm(2, 1).mean().item<double>();
}

double diversity(const torch::Tensor& embeddings, int pairs, uint64_t seed) {
  check_rows(embeddings, "diversity");
  const torch::Tensor e = as_double_cpu(embeddings);
  const int64_t n = e.size(0), count = std::min<int64_t>(pairs, n);
  std::mt19937_64 rng(seed);
  std::vector<int64_t> first = permutation(n, rng), second = permutation(n, rng);
  first.resize(count), second.resize(count);
  const torch::Tensor a = e.index_select(0, torch::tensor(first)), b = e.index_select(0, torch::tensor(second));
  return (a - b).norm(2, 1).mean().item<double>();
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval r;
  r.count = int(values.size());
  if (values.empty()) return r;
  const double n = double(values.size());
  r.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double var = 0;
  for (double v : values) var += (v - r.mean) * (v - r.mean);
  r.interval = 1.96 * std::sqrt(var / n) / std::sqrt(n);
  return r;
}

double pose_distance(const JointTrack& track, int frame_a, int frame_b) {
  double sum = 0;
  for (int j = 0; j < track.n_joints; ++j) {
    const double *a = track.at(frame_a, j), *b = track.at(frame_b, j);
    sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return sum / track.n_joints;
}

static void check_boundaries(const JointTrack& track, const std::vector<int>& first_frames) {
  for (size_t i = 1; i < first_frames.size(); ++i)
    if (first_frames[i] < 1 || first_frames[i] >= track.n_frames || first_frames[i] <= first_frames[i - 1])
      fail_internal("transition distance: bad segment boundaries");
}

std::vector<double> transition_distances(const JointTrack& track, const std::vector<int>& first_frames) {
  check_boundaries(track, first_frames);
  std::vector<double> d;
  for (size_t i = 1; i < first_frames.size(); ++i)
    d.push_back(pose_distance(track, first_frames[i] - 1, first_frames[i]));
  return d;
}

std::vector<double> aligned_transition_distances(const JointTrack& track, const std::vector<int>& first_frames,
                                                 const std::vector<double>& heading) {
  check_boundaries(track, first_frames);
  if (int(heading.size()) != track.n_frames) fail_internal("aligned transition distance: one heading per frame");
  std::vector<double> d;
  for (size_t i = 1; i < first_frames.size(); ++i) {
    const int b = first_frames[i];
    const Mat3 turn = axis_rotation(1, heading[b - 1] - heading[b]);
    const double *root_b = track.at(b, 0), *root_prev = track.at(b - 1, 0);
    JointTrack pair;  // frame 0: last of segment i; frame 1: first of segment i+1, aligned
    pair.n_frames = 2, pair.n_joints = track.n_joints;
    pair.xyz.resize(size_t(2) * track.n_joints * 3);
    for (int j = 0; j < track.n_joints; ++j) {
      const double* p = track.at(b, j);
      const Vec3 q = apply(turn, {p[0] - root_b[0], p[1] - root_b[1], p[2] - root_b[2]});
      double* out = pair.at(1, j);
      out[0] = q[0] + root_prev[0], out[1] = q[1] + root_b[1], out[2] = q[2] + root_prev[2];  // planar shift
      std::copy(track.at(b - 1, j), track.at(b - 1, j) + 3, pair.at(0, j));
    }
    d.push_back(pose_distance(pair, 0, 1));
  }
  return d;
}

std::vector<double> jerk_curve(const JointTrack& track, int first, int count) {
  if (first < 0 || count < 4 || first + count > track.n_frames) fail_internal("jerk_curve: window outside the track");
  std::vector<double> curve;
  for (int t = first; t + 3 < first + count; ++t) {
    double peak = 0;
    for (int j = 0; j < track.n_joints; ++j) {
      const double *p0 = track.at(t, j), *p1 = track.at(t + 1, j), *p2 = track.at(t + 2, j), *p3 = track.at(t + 3, j);
      double l1 = 0;
      for (int c = 0; c < 3; ++c) l1 += std::abs(p3[c] - 3 * p2[c] + 3 * p1[c] - p0[c]);
      peak = std::max(peak, l1);
    }
    curve.push_back(peak);
  }
  return curve;
}

double mean_jerk(const std::vector<JointTrack>& tracks) {
  double sum = 0;
  int64_t count = 0;
  for (const JointTrack& t : tracks) {
    if (t.n_frames < 4) continue;
    for (double v : jerk_curve(t, 0, t.n_frames)) sum += v, ++count;
  }
  return count ? sum / double(count) : 0.0;
}

TransitionJerk transition_jerk(const std::vector<std::vector<double>>& curves, double gt_mean_jerk) {
  TransitionJerk r;
  if (curves.empty()) return r;
  r.mean_curve.assign(curves[0].size(), 0.0);
  for (const auto& c : curves) {
    if (c.size() != r.mean_curve.size()) fail_internal("transition_jerk: curves of different lengths");
    for (size_t k = 0; k < c.size(); ++k) r.mean_curve[k] += c[k] / double(curves.size());
  }
  for (double v : r.mean_curve) {
    r.peak_jerk = std::max(r.peak_jerk, v);
    r.area_under_jerk += std::abs(v - gt_mean_jerk);
  }
  return r;
}

SegmentJerk segment_jerk(const JointTrack& track, int first, int count) {
  SegmentJerk r;
  if (count < 4) return r;
  double sum = 0;
  for (double v : jerk_curve(track, first, count)) {
    sum += v, r.peak = std::max(r.peak, v);
    ++r.values;
  }
  r.mean = sum / r.values;
  return r;
}

std::vector<int> foot_joints(const std::vector<std::string>& joint_names) {
  std::vector<int> feet;
  for (size_t j = 0; j < joint_names.size(); ++j) {
    std::string n = joint_names[j];
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (n.find("foot") != std::string::npos || n.find("toe") != std::string::npos ||
        n.find("ankle") != std::string::npos)
      feet.push_back(int(j));
  }
  return feet;
}

FootSkating foot_skating(const JointTrack& track, const std::vector<int>& feet, double fps, int first, int count,
                         double contact_height, double max_speed) {
  if (first < 0 || count < 0 || first + count > track.n_frames) fail_internal("foot_skating: frames outside the track");
  FootSkating r;
  if (feet.empty() || count < 2) return r;
  std::vector<double> heights;
  for (int t = 0; t < track.n_frames; ++t)
    for (int j : feet) heights.push_back(track.at(t, j)[1]);
  const size_t k = size_t(0.02 * double(heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + long(k), heights.end());
  const double floor = heights[k];
  for (int t = first; t + 1 < first + count; ++t)
    for (int j : feet) {
      const double *a = track.at(t, j), *b = track.at(t + 1, j);
      if (b[1] - floor > contact_height) continue;
      ++r.contact;
      if (std::hypot(b[0] - a[0], b[2] - a[2]) * fps > max_speed) ++r.skating;
    }
  return r;
}

double mean_root_speed(const JointTrack& track, double fps, int first, int count) {
  if (first < 0 || count < 0 || first + count > track.n_frames)
    fail_internal("mean_root_speed: frames outside the track");
  if (count < 2) return 0.0;
  double sum = 0;
  for (int t = first; t + 1 < first + count; ++t) {
    const double *a = track.at(t, 0), *b = track.at(t + 1, 0);
    sum += std::hypot(b[0] - a[0], b[2] - a[2]);
  }
  return sum * fps / double(count - 1);
}

std::vector<int> torso_joints(const std::vector<std::string>& joint_names, const std::vector<int>& parents) {
  if (parents.size() != joint_names.size()) fail_internal("torso_joints: names and parents differ in length");
  for (size_t j = 1; j < joint_names.size(); ++j) {
    std::string n = joint_names[j];
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (n.find("head") == std::string::npos) continue;
    std::vector<int> chain;
    for (int k = int(j); k > 0; k = parents[size_t(k)]) {
      if (parents[size_t(k)] >= k) fail_internal("torso_joints: parents out of order");
      chain.push_back(k);
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
  }
  return {};
}

}  // namespace pcmdm
