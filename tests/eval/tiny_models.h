#pragma once
// Tiny random models for the evaluation tests: a denoiser with the built-in text encoder on a
// synthetic data set, and evaluator options small enough to train in milliseconds.
#include "eval/evaluator_training.h"
#include "model/motion_model.h"
#include "data/dataset.h"
#include "text/builtin_text_encoder.h"
#include "text/word_tokenizer.h"

namespace pcmdm::testing {

inline MotionModel tiny_model(const Dataset& d, int past_frames, uint64_t seed) {
  torch::manual_seed(seed);
  MotionModel m;
  m.config.feature_dim = d.dim;
  m.config.latent_dim = 32, m.config.num_heads = 2, m.config.ff_dim = 64, m.config.num_layers = 1;
  m.config.past_frames = past_frames, m.config.text_dim = 32, m.config.max_frames = 64;
  m.denoiser = Denoiser(m.config);
  BuiltinTextEncoderConfig tc;
  tc.word_dim = 16, tc.num_layers = 1, tc.num_heads = 2, tc.ff_dim = 32, tc.dim = 32;
  auto text = BuiltinTextEncoder(tc, WordTokenizer::build(text_vocabulary(d)));
  m.text_module = text.ptr();
  m.text_encoder = text.ptr();
  m.mean = d.mean, m.std = d.std;
  m.skeleton = d.skeleton;
  m.fps = d.fps;
  m.feature_options = d.feature_options;
  m.min_frames = d.min_len, m.max_frames = d.max_len;
  m.denoiser->eval(), text->eval();
  return m;
}

inline EvaluatorTrainingOptions tiny_evaluator_options(int steps) {
  EvaluatorTrainingOptions eo;
  eo.config.latent_dim = 32, eo.config.num_heads = 2, eo.config.ff_dim = 64, eo.config.num_layers = 1;
  eo.config.embed_dim = 16, eo.config.text.word_dim = 16, eo.config.text.num_layers = 1;
  eo.config.text.num_heads = 2, eo.config.text.ff_dim = 32;
  eo.steps = steps;
  return eo;
}

}  // namespace pcmdm::testing
