#pragma once
// The trained artefact users load: the denoiser, its text encoder, the feature normalisation,
// the skeleton and frame rate the features belong to, and where it came from. Saved as a folder:
//   model.json         config (denoiser, text encoder, features, skeleton, fps, provenance)
//   model.safetensors  all weights (denoiser.*, text.*), mean/std, with a checksum in metadata
#include <torch/torch.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/denoiser.h"
#include "motion/features.h"
#include "motion/skeleton.h"
#include "text/text_encoder.h"

namespace pcmdm {

struct MotionModel {
  DenoiserConfig config;
  Denoiser denoiser{nullptr};
  std::shared_ptr<TextEncoder> text_encoder;
  std::shared_ptr<torch::nn::Module> text_module;  // the same encoder as a module (for saving)
  std::vector<float> mean, std;                    // feature normalisation, per dimension
  Skeleton skeleton;
  double fps = 30.0;
  FeatureOptions feature_options;
  int min_frames = 15, max_frames = 90;  // segment lengths seen in training
  nlohmann::json provenance;             // data set, licence, command, steps, final loss

  // `path`: a model folder (model.json + model.safetensors) or a checkpoint file inside one.
  static MotionModel load(const std::string& path, torch::Device device);
  void save(const std::string& dir) const;  // atomic per file

  torch::Tensor normalize(const torch::Tensor& features) const;    // (f - mean) / std
  torch::Tensor unnormalize(const torch::Tensor& features) const;  // f * std + mean
  torch::Device device() const;
};

}  // namespace pcmdm
