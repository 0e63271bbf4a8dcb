#include "tiny_model.h"

#include <cmath>

#include "motion/features.h"
#include "text/builtin_text_encoder.h"

namespace pcmdm::testing {

std::vector<std::string> tiny_vocabulary_texts() {
  return {"walk forward", "turn left", "sit down", "wave the right hand", "jump", "a person runs in a circle"};
}

MotionModel tiny_model(int past_frames) {
  torch::manual_seed(7);
  MotionModel m;
  m.skeleton = Skeleton::smpl_neutral();
  const int J = m.skeleton.n_joints(), D = feature_dim(J);
  m.config.feature_dim = D;
  m.config.latent_dim = 32;
  m.config.num_heads = 2;
  m.config.ff_dim = 64;
  m.config.num_layers = 2;
  m.config.dropout = 0;
  m.config.past_frames = past_frames;
  m.config.text_dim = 16;
  m.config.max_frames = 120;
  m.denoiser = Denoiser(m.config);
  BuiltinTextEncoderConfig text;
  text.word_dim = 16, text.num_layers = 1, text.num_heads = 2, text.ff_dim = 32, text.dropout = 0, text.dim = 16;
  BuiltinTextEncoder encoder(text, WordTokenizer::build(tiny_vocabulary_texts()));
  m.text_module = encoder.ptr();
  m.text_encoder = encoder.ptr();
  // Normalisation around a standing body (Z-up: the root turned +90 degrees about X, 0.9 m high),
  // so that the random network's motions look like a person moving rather than a tangle.
  m.mean.assign(D, 0.f);
  m.std.assign(D, 0.15f);
  m.mean[0] = 0.9f, m.std[0] = 0.05f;
  m.std[1] = m.std[2] = 0.02f;
  for (int j = 0; j < J; ++j) {
    float* r = &m.mean[3 + 6 * j];
    r[0] = 1, r[4] = 1;               // identity rows (1 0 0) (0 1 0)
    if (j == 0) r[4] = 0, r[5] = -1;  // Rx(+90): rows (1 0 0) (0 0 -1)
  }
  m.fps = 30;
  m.min_frames = 15;
  m.max_frames = 60;
  m.provenance = {{"note", "random weights, for tests"}};
  m.denoiser->eval();
  encoder->eval();
  return m;
}

std::string save_tiny_model(const std::string& dir, int past_frames) {
  tiny_model(past_frames).save(dir);
  return dir;
}

}  // namespace pcmdm::testing
