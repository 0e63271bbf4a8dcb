#pragma once
// MDM's geometric losses (Tevet et al., ICLR 2023, Eq. 3-5), on the joint positions that forward
// kinematics gives from the normalised features, so that the loss sees what a viewer sees:
//   L_pos = ||FK(x0) - FK(x0_hat)||^2                                  positions
//   L_vel = ||(FK(x0)_{t+1} - FK(x0)_t) - (FK(x0_hat)_{t+1} - FK(x0_hat)_t)||^2   velocities
//   L_fc  = ||(FK(x0_hat)_{t+1} - FK(x0_hat)_t) * f_t||^2               feet that stand must not slide
// f_t = 1 where the real foot joint is in contact: within 5 cm of the clip's floor and slower than
// 0.5 m/s (eval/metrics.h's foot-skating rule, so the loss and the measure agree). Positions are in
// metres and relative to the root, except for L_vel and L_fc, which keep the root's travel so that
// a foot that slides because the body glides is caught too.
// Eq. 7's x0 term sees every feature dimension alike; a small error of a hip's rotation moves the
// toe by the whole leg, and nothing in Eq. 7 says so: these terms do.
#include <torch/torch.h>

#include <vector>

#include "motion/skeleton.h"

namespace pcmdm {

struct GeometricWeights {
  double position = 0, velocity = 0, foot_contact = 0;  // MDM's lambda_pos, lambda_vel, lambda_fc
  bool any() const { return position > 0 || velocity > 0 || foot_contact > 0; }
};

// Differentiable features -> joint positions for one skeleton (docs/FEATURES.md's layout:
// [root height, root planar velocity (2), 6D rotation of every joint, root first]).
class FeatureKinematics {
 public:
  // mean/std: the data set's normalisation (features are normalised in training).
  FeatureKinematics(const Skeleton& skeleton, const std::vector<float>& mean, const std::vector<float>& std, double fps,
                    torch::Device device);

  // x [B, T, D] normalised -> joint positions [B, T, J, 3] in metres, the root's ground-plane
  // travel integrated from frame 0 (as features_to_motion).
  torch::Tensor joint_positions(const torch::Tensor& x) const;
  const std::vector<int64_t>& feet() const { return feet_; }
  int up_axis() const { return up_; }
  double fps() const { return fps_; }

 private:
  std::vector<int64_t> parents_, feet_;
  torch::Tensor offsets_;     // [J, 3] metres
  torch::Tensor mean_, std_;  // [D]
  int up_ = 1;
  double fps_ = 30.0;
  int64_t plane0_ = 0, plane1_ = 2;
};

// Batched Gram-Schmidt of the first two rows (rotation.h's convention): [..., 6] -> [..., 3, 3].
torch::Tensor rotation_6d_to_matrix(const torch::Tensor& d6);

struct GeometricTerms {
  torch::Tensor position, velocity, foot_contact;  // each a scalar (zero when its weight is 0)
  torch::Tensor total;                             // the weighted sum
};

// The terms on padded rows: mask [B, T] bool (true = real frame); velocities need both frames real.
GeometricTerms geometric_loss(const FeatureKinematics& kinematics, const torch::Tensor& x0_hat, const torch::Tensor& x0,
                              const torch::Tensor& mask, const GeometricWeights& w);

}  // namespace pcmdm
