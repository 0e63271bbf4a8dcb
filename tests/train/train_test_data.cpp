#include "train_test_data.h"

#include <algorithm>
#include <cmath>

#include "data/bandai_text.h"
#include "data/windows.h"
#include "io/bvh.h"
#include "motion/features.h"
#include "test_support.h"

namespace pcmdm::testing {

Dataset synthetic_dataset(int sources, int pairs_per_source) {
  const char* words[] = {"forward", "left", "right", "up", "down", "around"};
  Dataset d;
  d.name = "synthetic";
  d.fps = 30;
  d.skeleton.names = {"root", "child"};
  d.skeleton.parents = {-1, 0};
  d.skeleton.offsets = {{0, 0, 0}, {0, 1, 0}};
  d.skeleton.end_sites = {{0, 0, 0}, {0, 0, 0}};
  d.skeleton.has_end_site = {false, false};
  d.skeleton.up_axis = 1;
  d.skeleton.metres_per_unit = 1;
  d.dim = feature_dim(2);
  d.min_len = 15;
  d.max_len = 24;
  auto motion = [&](int src, int n, int offset) {
    std::vector<float> f;
    for (int t = 0; t < n; ++t)
      for (int k = 0; k < d.dim; ++k)
        f.push_back(float(std::sin(0.15 * (t + offset) * (1 + k % 3) + src + 0.3 * k) * (1 + 0.2 * k)));
    return f;
  };
  for (int s = 0; s < sources; ++s) {
    const std::string w = words[s % 6];
    const Segment proto{0, {"move " + w, w + " motion"}};
    for (int p = 0; p < pairs_per_source; ++p) {
      const int n1 = 16 + (3 * p + s) % 9, n2 = 24 - (2 * p + s) % 9;
      Sample pair{"src" + std::to_string(s), Split::Train, 40 * p, {proto, proto}, motion(s, n1 + n2, 40 * p)};
      pair.segments[0].n_frames = n1;
      pair.segments[1].n_frames = n2;
      d.pairs.push_back(pair);
      Sample clip{"src" + std::to_string(s), Split::Train, 40 * p, {proto}, motion(s, n2, 40 * p)};
      clip.segments[0].n_frames = n2;
      d.clips.push_back(clip);
    }
    d.sources.push_back({"src" + std::to_string(s), Split::Train, 40 * pairs_per_source + 48});
  }
  compute_normalisation(d);
  return d;
}

Dataset bandai_dataset(const std::vector<std::string>& clips, int max_len, int source_frames) {
  const std::string shared = shared_dir();
  if (shared.empty()) return {};
  Dataset d;
  d.name = "bandai";
  d.min_len = 15;
  d.max_len = max_len;
  for (const std::string& clip : clips) {
    BvhClip bvh = read_bvh(shared + "/data/bandai/ds2/data/dataset-2_" + clip + ".bvh");
    bvh.motion = bvh.motion.slice(0, std::min(source_frames, bvh.motion.n_frames));
    d.skeleton = bvh.skeleton;
    d.fps = bvh.motion.fps;
    d.dim = feature_dim(bvh.skeleton.n_joints());
    const size_t cut = clip.rfind('_'), style = clip.rfind('_', cut - 1);
    const std::vector<std::string> texts =
        bandai_texts("dataset-2_" + clip.substr(0, style), "dataset-2_" + clip.substr(style + 1, cut - style - 1));
    for (const PairCut& c : pair_cuts(bvh.motion.n_frames, d.min_len, max_len, stable_hash(clip))) {
      d.pairs.push_back(make_sample(d.skeleton, bvh.motion, c.first, {{c.n1, texts}, {c.n2, texts}}, d.feature_options,
                                    clip, Split::Train));
    }
    for (const Window& w : clip_windows(bvh.motion.n_frames, d.min_len, max_len))
      d.clips.push_back(
          make_sample(d.skeleton, bvh.motion, w.first, {{w.n_frames, texts}}, d.feature_options, clip, Split::Train));
    d.sources.push_back({clip, Split::Train, bvh.motion.n_frames});
  }
  compute_normalisation(d);
  return d;
}

RunConfig tiny_run_config(double dropout) {
  RunConfig c;
  c.denoiser.latent_dim = 32;
  c.denoiser.num_heads = 2;
  c.denoiser.ff_dim = 64;
  c.denoiser.num_layers = 1;
  c.denoiser.dropout = dropout;
  c.denoiser.past_frames = 5;
  c.denoiser.max_frames = 120;
  c.text_encoder.word_dim = 16;
  c.text_encoder.num_layers = 1;
  c.text_encoder.num_heads = 2;
  c.text_encoder.ff_dim = 32;
  c.text_encoder.dropout = dropout;
  c.text_encoder.dim = 16;
  c.train.batch_size = 4;
  c.train.lr = 1e-3;
  c.train.save_every = 1000;
  return c;
}

}  // namespace pcmdm::testing
