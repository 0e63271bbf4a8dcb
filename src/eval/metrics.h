#pragma once
// The metrics of the paper's Tables 1-2 (Sec. 5.2) and FlowMDM's transition smoothness measures,
// on evaluator embeddings (torch tensors, computed in float64) and on joint positions (plain C++).
// Definitions and where they come from: docs/EVALUATION.md.
#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "motion/joint_track.h"  // JointTrack, body_motion

namespace pcmdm {

// ---- Embedding metrics (rows of [N, E] tensors; any float dtype, any device) ----

// FID = |mu1 - mu2|^2 + tr(S1 + S2 - 2 (S1 S2)^{1/2}), means and (unbiased) covariances of the rows.
double frechet_distance(const torch::Tensor& a, const torch::Tensor& b);
// The same from the statistics; tr (S1 S2)^{1/2} = tr (S1^{1/2} S2 S1^{1/2})^{1/2}, both by a
// symmetric eigendecomposition (S1^{1/2} S2 S1^{1/2} is symmetric positive semi-definite).
double frechet_distance(const torch::Tensor& mu1, const torch::Tensor& cov1, const torch::Tensor& mu2,
                        const torch::Tensor& cov2);

// R-precision top-1..top_k: row i of `motion` against its own text (row i of `text`) and the
// other texts of its pool; pools are consecutive runs of `pool_size` rows (a remainder shorter than
// pool_size is left out, unless there are fewer rows than pool_size: then one pool of all).
// Ranked by Euclidean distance. `text_keys`, when given, names each text: rows with the same key
// count as ONE candidate (identical prompts in a pool are not "mismatched").
std::vector<double> r_precision(const torch::Tensor& motion, const torch::Tensor& text, int pool_size = 32,
                                int top_k = 3, const std::vector<std::string>& text_keys = {});

// MultimodalDist: mean Euclidean distance between row i of `motion` and row i of `text`.
double multimodal_distance(const torch::Tensor& motion, const torch::Tensor& text);

// Diversity: mean distance of `pairs` random pairs (two draws without replacement, as in the T2M
// evaluation code; pairs is capped at N), seeded.
double diversity(const torch::Tensor& embeddings, int pairs = 300, uint64_t seed = 0);

// Mean and the half-width of the 95% interval over repetitions: 1.96 * std / sqrt(n), std with
// 1/n (np.std, as the T2M/FlowMDM evaluation scripts).
struct MeanInterval {
  double mean = 0, interval = 0;
  int count = 0;
};
MeanInterval mean_interval(const std::vector<double>& values);

// ---- Joint-position metrics (JointTrack and body_motion: motion/joint_track.h) ----

// Mean over joints of |p_j(a) - p_j(b)|.
double pose_distance(const JointTrack& track, int frame_a, int frame_b);

// Transition Distance (TEACH): for each boundary, the pose distance between the last frame of
// segment i and the first frame of segment i+1 (first_frames[i+1] - 1 and first_frames[i+1]),
// one value per boundary.
std::vector<double> transition_distances(const JointTrack& track, const std::vector<int>& first_frames);

// The same after alignment: segment i+1 (to the end of the track) is rotated about the vertical
// through its first root position by heading(last of i) - heading(first of i+1) and translated on
// the ground plane so its first root position lands on segment i's last. `heading` holds one yaw
// angle (radians, about +Y) per frame; the root is joint 0.
std::vector<double> aligned_transition_distances(const JointTrack& track, const std::vector<int>& first_frames,
                                                 const std::vector<double>& heading);

// Jerk per frame (FlowMDM): the third finite difference of the positions (per frame^3, not per
// second), its L1 norm over x, y, z, maximum over joints. frames [first, first + count) give
// count - 3 values; value k is the jerk of frames first + k .. first + k + 3.
std::vector<double> jerk_curve(const JointTrack& track, int first, int count);

// The ground truth's mean jerk: the mean of jerk_curve over every frame of every track.
double mean_jerk(const std::vector<JointTrack>& tracks);

// Peak Jerk and Area Under the Jerk curve around transitions (FlowMDM): the jerk curves of windows
// centred on the transitions are averaged frame by frame; PJ = the maximum of the mean curve,
// AUJ = sum over its frames of |mean curve - gt_mean_jerk|. All curves must have the same length.
struct TransitionJerk {
  double peak_jerk = 0, area_under_jerk = 0;
  std::vector<double> mean_curve;
};
TransitionJerk transition_jerk(const std::vector<std::vector<double>>& curves, double gt_mean_jerk);

// ---- Plausibility inside segments (docs/EVALUATION.md, "Plausibility") ----

// Jerk inside one segment [first, first + count): mean and peak of jerk_curve over the windows
// that lie wholly inside it (count - 3 values; none for count < 4).
struct SegmentJerk {
  double mean = 0, peak = 0;
  int values = 0;
};
SegmentJerk segment_jerk(const JointTrack& track, int first, int count);

// The foot joints of a skeleton, found by name (foot, toe, ankle; any case): Bandai's
// Foot_L/Toes_L/Foot_R/Toes_R, SMPL's L_Ankle/L_Foot/..., CMU's LeftFoot/LeftToeBase/...
std::vector<int> foot_joints(const std::vector<std::string>& joint_names);

// Foot skating (GMD / OmniControl): a foot joint counts as in contact at frame t+1 when it is
// within `contact_height` (m) of the floor, and as skating when it then moves faster than
// `max_speed` (m/s) on the ground plane between frames t and t+1. The floor is the 2nd percentile of
// the track's foot-joint heights (so a clip that floats or sinks is judged against its own floor).
// Returns the counts so that ratios can be pooled over clips: ratio = skating / contact.
struct FootSkating {
  int64_t skating = 0, contact = 0;
  double ratio() const { return contact ? double(skating) / double(contact) : 0.0; }
};
FootSkating foot_skating(const JointTrack& track, const std::vector<int>& feet, double fps, int first, int count,
                         double contact_height = 0.05, double max_speed = 0.5);

// Mean horizontal (x, z) speed of the root (joint 0) over frames [first, first + count), m/s.
double mean_root_speed(const JointTrack& track, double fps, int first, int count);

// The torso: the joints on the chain from the root to the head (the first joint whose name holds
// "head", any case), the root excluded: Bandai's Spine, Chest, Neck, Head; SMPL's Spine1-3, Neck,
// Head. Empty when no joint is named so. Its body motion is what a bow bends and a wave hardly
// moves, so a held torso under moving hands is not read as a bow.
std::vector<int> torso_joints(const std::vector<std::string>& joint_names, const std::vector<int>& parents);

// The window of `window` frames around a boundary: [boundary - window/2, boundary + window - window/2).
inline int jerk_window_start(int boundary, int window) { return boundary - window / 2; }

}  // namespace pcmdm
