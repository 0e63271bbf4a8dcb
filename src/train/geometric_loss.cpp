#include "train/geometric_loss.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "util/error.h"

namespace pcmdm {

torch::Tensor rotation_6d_to_matrix(const torch::Tensor& d6) {
  namespace F = torch::nn::functional;
  const auto opts = F::NormalizeFuncOptions().dim(-1).eps(1e-12);
  const torch::Tensor b1 = F::normalize(d6.narrow(-1, 0, 3), opts);
  const torch::Tensor a2 = d6.narrow(-1, 3, 3);
  const torch::Tensor b2 = F::normalize(a2 - (b1 * a2).sum(-1, true) * b1, opts);
  const torch::Tensor b3 = torch::cross(b1, b2, -1);
  return torch::stack({b1, b2, b3}, -2);  // rows
}

FeatureKinematics::FeatureKinematics(const Skeleton& skeleton, const std::vector<float>& mean,
                                     const std::vector<float>& std, double fps, torch::Device device)
    : up_(skeleton.up_axis), fps_(fps) {
  const int64_t J = skeleton.n_joints(), D = 3 + 6 * J;
  if (int64_t(mean.size()) != D || int64_t(std.size()) != D)
    fail_internal("FeatureKinematics: normalisation does not fit the skeleton");
  if (!(fps_ > 0)) fail_internal("FeatureKinematics: frame rate must be positive");
  if (up_ != 1 && up_ != 2) fail_internal("FeatureKinematics: up axis must be 1 (Y) or 2 (Z)");
  plane0_ = 0, plane1_ = up_ == 1 ? 2 : 1;  // the ground-plane axes in increasing order
  std::vector<float> offsets;
  for (int64_t j = 0; j < J; ++j) {
    parents_.push_back(skeleton.parents[size_t(j)]);
    for (double c : skeleton.offsets[size_t(j)]) offsets.push_back(float(c * skeleton.metres_per_unit));
    std::string n = skeleton.names[size_t(j)];
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (n.find("foot") != std::string::npos || n.find("toe") != std::string::npos ||
        n.find("ankle") != std::string::npos)
      feet_.push_back(j);
  }
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  offsets_ = torch::tensor(offsets, f32).view({J, 3}).to(device);
  mean_ = torch::tensor(mean, f32).to(device);
  std_ = torch::tensor(std, f32).to(device);
}

torch::Tensor FeatureKinematics::joint_positions(const torch::Tensor& x) const {
  const int64_t B = x.size(0), T = x.size(1), J = int64_t(parents_.size());
  const torch::Tensor raw = x * std_ + mean_;
  const torch::Tensor velocity = raw.narrow(-1, 1, 2);
  // The ground-plane travel: cumulative velocity with frame 0's left out (features_to_motion).
  const torch::Tensor travel = velocity.cumsum(1) - velocity.narrow(1, 0, 1);
  std::vector<torch::Tensor> axes(3);
  axes[size_t(up_)] = raw.select(-1, 0);
  axes[size_t(plane0_)] = travel.select(-1, 0);
  axes[size_t(plane1_)] = travel.select(-1, 1);
  const torch::Tensor root = torch::stack(axes, -1);  // [B, T, 3]
  const torch::Tensor local = rotation_6d_to_matrix(raw.narrow(-1, 3, 6 * J).view({B, T, J, 6}));
  const size_t joints = size_t(J);
  std::vector<torch::Tensor> world(joints), position(joints);
  for (int64_t j = 0; j < J; ++j) {
    const int64_t p = parents_[size_t(j)];
    const torch::Tensor r = local.select(2, j);
    if (p < 0) {
      world[size_t(j)] = r;
      position[size_t(j)] = root;
    } else {
      world[size_t(j)] = torch::matmul(world[size_t(p)], r);
      position[size_t(j)] = position[size_t(p)] + torch::matmul(world[size_t(p)], offsets_[j].view({3, 1})).squeeze(-1);
    }
  }
  return torch::stack(position, 2);  // [B, T, J, 3]
}

namespace {

// Per row, the 2nd percentile of the real frames' foot heights [B, T, F] -> [B, 1, 1].
torch::Tensor floor_height(const torch::Tensor& foot_heights, const torch::Tensor& mask) {
  const int64_t B = foot_heights.size(0), F = foot_heights.size(2);
  const torch::Tensor filled = foot_heights.masked_fill(mask.logical_not().unsqueeze(-1), 1e9).view({B, -1});
  const torch::Tensor sorted = std::get<0>(filled.sort(1));
  const torch::Tensor count = mask.sum(1) * F;  // [B]
  const torch::Tensor k = ((count - 1).clamp_min(0).to(torch::kFloat64) * 0.02).floor().to(torch::kInt64);
  return sorted.gather(1, k.unsqueeze(1)).view({B, 1, 1});
}

}  // namespace

GeometricTerms geometric_loss(const FeatureKinematics& fk, const torch::Tensor& x0_hat, const torch::Tensor& x0,
                              const torch::Tensor& mask, const GeometricWeights& w) {
  GeometricTerms out;
  const torch::Tensor zero = torch::zeros({}, x0.options());
  out.position = out.velocity = out.foot_contact = zero;
  out.total = zero;
  if (!w.any()) return out;
  const torch::Tensor real = mask.to(torch::kBool);
  const torch::Tensor p_hat = fk.joint_positions(x0_hat), p = fk.joint_positions(x0);  // [B, T, J, 3]
  const torch::Tensor both = real.narrow(1, 1, real.size(1) - 1) & real.narrow(1, 0, real.size(1) - 1);
  auto per_frame = [](const torch::Tensor& m) { return m.unsqueeze(-1).unsqueeze(-1); };  // [B, T, 1, 1]
  auto mean_sq = [&](const torch::Tensor& e, const torch::Tensor& m) {
    const torch::Tensor weight = per_frame(m).to(e.dtype()).expand_as(e);
    return (e.pow(2) * weight).sum() / weight.sum().clamp_min(1.0);
  };
  if (w.position > 0) {
    const torch::Tensor rel_hat = p_hat - p_hat.narrow(2, 0, 1), rel = p - p.narrow(2, 0, 1);
    out.position = mean_sq(rel_hat - rel, real);
  }
  const int64_t T = p.size(1);
  const torch::Tensor v_hat = p_hat.narrow(1, 1, T - 1) - p_hat.narrow(1, 0, T - 1);
  if (w.velocity > 0) {
    const torch::Tensor v = p.narrow(1, 1, T - 1) - p.narrow(1, 0, T - 1);
    out.velocity = mean_sq(v_hat - v, both);
  }
  if (w.foot_contact > 0 && !fk.feet().empty()) {
    const torch::Tensor feet = torch::tensor(fk.feet(), torch::kInt64).to(x0.device());
    torch::Tensor contact;  // [B, T-1, F]: the real foot stands at frame t+1
    {
      torch::NoGradGuard labels_only;
      const torch::Tensor heights = p.index_select(2, feet).select(-1, fk.up_axis());  // [B, T, F]
      const torch::Tensor v = (p.narrow(1, 1, T - 1) - p.narrow(1, 0, T - 1)).index_select(2, feet);
      const torch::Tensor speed = (v.pow(2).sum(-1) - v.select(-1, fk.up_axis()).pow(2)).clamp_min(0).sqrt();
      const torch::Tensor near = (heights.narrow(1, 1, T - 1) - floor_height(heights, real)) < 0.05;
      contact = near & (speed < 0.5 / fk.fps()) & both.unsqueeze(-1);
    }
    const torch::Tensor slide = v_hat.index_select(2, feet);  // [B, T-1, F, 3]
    const torch::Tensor weight = contact.unsqueeze(-1).to(slide.dtype()).expand_as(slide);
    out.foot_contact = (slide.pow(2) * weight).sum() / weight.sum().clamp_min(1.0);
  }
  out.total = out.position * w.position + out.velocity * w.velocity + out.foot_contact * w.foot_contact;
  return out;
}

}  // namespace pcmdm
