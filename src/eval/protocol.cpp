#include "eval/protocol.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "data/bandai_text.h"  // action_of: per-action tables
#include "eval/evaluator_training.h"
#include "export/decoded_motion.h"
#include "motion/features.h"
#include "sampling/stream_generator.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// One stream to generate: its prompts and the real samples it was drawn from.
struct StreamItem {
  std::vector<Prompt> prompts;
  std::vector<int> n_frames;
  std::string text;               // "text_1, text_2": what the stream is scored against
  const Sample* real = nullptr;   // pairs: the real pair; mixed: the first clip
  const Sample* real2 = nullptr;  // mixed: the second clip
};

// What one method (or the real data) produced in one repetition of one stream kind.
struct Collected {
  std::vector<std::vector<float>> motions;   // whole streams, unnormalised
  std::vector<std::vector<float>> segments;  // each segment cut out and re-canonicalised
  std::vector<int> segment_position;         // 0 for a stream's first segment, 1 for its second
  std::vector<double> td, td_aligned;
  std::vector<std::vector<double>> jerk_curves;
  std::vector<std::string> own_texts;  // when set: what the motions are scored against instead
  // Plausibility inside segments: per segment, and the root speed and body motion per action.
  std::vector<double> segment_jerk, segment_jerk_peak;
  FootSkating skating;
  std::map<std::string, std::vector<double>> speed_by_action, body_motion_by_action, torso_motion_by_action;
};

uint64_t mix(uint64_t a, uint64_t b) {  // splitmix64 of a combination: stable stream seeds
  uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

template <class T>
void shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
}

std::vector<double> as_double(const std::vector<float>& f) { return {f.begin(), f.end()}; }

bool fits(const std::vector<int>& n_frames, const std::vector<EvalMethod>& methods, const EvalOptions& o) {
  for (const EvalMethod& m : methods) {
    for (int n : n_frames)
      if (n < m.model->min_frames || n > m.model->max_frames) return false;
    std::vector<SegmentPlan> plan;
    for (int n : n_frames) plan.push_back({torch::Tensor(), n});
    try {
      check_plan(m.sampler, plan, o.sampler_options, m.model->config.max_frames);
    } catch (const Error&) {
      return false;
    }
  }
  return true;
}

// `count` indices into `n` candidates: shuffled, and reshuffled when more are needed than there are.
std::vector<size_t> draw(size_t n, int count, std::mt19937_64& rng) {
  std::vector<size_t> out, order(n);
  while (int(out.size()) < count) {
    for (size_t i = 0; i < n; ++i) order[i] = i;
    shuffle(order, rng);
    for (size_t i = 0; i < n && int(out.size()) < count; ++i) out.push_back(order[i]);
  }
  return out;
}

class Evaluation {
 public:
  Evaluation(MotionClipEvaluator& ev, const Dataset& data, const std::vector<EvalMethod>& methods, const EvalOptions& o)
      : ev_(ev), data_(data), methods_(methods), o_(o) {
    window_ = std::min(o.jerk_window, 2 * data.min_len);
    check_input(window_ >= 4, "--jerk-window", "must be at least 4 frames");
    for (const Sample& s : data.pairs)
      if (s.split == data.eval_split) pairs_.push_back(&s);
    for (const Sample& s : data.clips)
      if (s.split == data.eval_split) clips_.push_back(&s);
    std::vector<JointTrack> real_tracks;
    for (const Sample* s : clips_.empty() ? pairs_ : clips_) real_tracks.push_back(track_of(*s).joints);
    gt_mean_jerk_ = mean_jerk(real_tracks);
    feet_ = foot_joints(data.skeleton.names);
    torso_ = torso_joints(data.skeleton.names, data.skeleton.parents);
  }

  EvalReport run() {
    EvalReport report;
    std::vector<std::pair<std::string, std::vector<StreamItem>>> kinds;
    if (o_.pairs_stream) kinds.emplace_back("pairs", pair_candidates());
    if (o_.mixed_stream) kinds.emplace_back("mixed", mixed_candidates());
    int64_t total = 0;
    for (auto& [name, candidates] : kinds)
      if (!candidates.empty()) total += int64_t(o_.reps) * o_.samples * int64_t(methods_.size());
    for (auto& [name, candidates] : kinds) {
      StreamResult r;
      r.stream = name;
      r.candidates = int(candidates.size());
      if (!candidates.empty()) r.rows = evaluate_stream(name, candidates, total);
      report.streams.push_back(r);
    }
    report.setup = setup_json();
    return report;
  }

 private:
  std::vector<StreamItem> pair_candidates() {
    std::vector<StreamItem> items;
    for (const Sample* s : pairs_) {
      StreamItem it;
      for (const Segment& seg : s->segments) {
        it.prompts.push_back({seg.texts.at(0), seg.n_frames / data_.fps});
        it.n_frames.push_back(seg.n_frames);
      }
      it.text = joined_text(*s);
      it.real = s;
      if (fits(it.n_frames, methods_, o_)) items.push_back(it);
    }
    return items;
  }

  // Candidates for the first prompt; the second is drawn per repetition (a clip with another text).
  std::vector<StreamItem> mixed_candidates() {
    std::vector<StreamItem> items;
    for (const Sample* s : clips_) {
      StreamItem it;
      it.prompts.push_back({s->segments[0].texts.at(0), s->n_frames() / data_.fps});
      it.n_frames.push_back(s->n_frames());
      it.real = s;
      items.push_back(it);
    }
    bool two_texts = false;
    for (const auto& it : items) two_texts = two_texts || it.prompts[0].text != items[0].prompts[0].text;
    if (!two_texts) items.clear();  // one instruction only: no mixed stream exists
    return items;
  }

  std::vector<StreamItem> draw_items(const std::string& kind, const std::vector<StreamItem>& candidates, int rep) {
    std::mt19937_64 rng(mix(o_.seed, 1000 + rep));
    std::vector<StreamItem> items;
    for (size_t i : draw(candidates.size(), o_.samples, rng)) {
      StreamItem it = candidates[i];
      if (kind == "mixed") {
        for (int attempt = 0; attempt < 1000; ++attempt) {
          const StreamItem& other = candidates[rng() % candidates.size()];
          std::vector<int> n = {it.n_frames[0], other.n_frames[0]};
          if (other.prompts[0].text == it.prompts[0].text || !fits(n, methods_, o_)) continue;
          it.prompts.push_back(other.prompts[0]);
          it.n_frames.push_back(other.n_frames[0]);
          it.real2 = other.real;
          break;
        }
        if (it.prompts.size() < 2) continue;
        it.text = it.prompts[0].text + ", " + it.prompts[1].text;
      }
      items.push_back(it);
    }
    check_input(!items.empty(), "eval", "no " + kind + " stream of the evaluation split fits the models' lengths");
    return items;
  }

  std::vector<EvalRow> evaluate_stream(const std::string& kind, const std::vector<StreamItem>& candidates,
                                       int64_t total) {
    const bool mixed = kind == "mixed";
    reference_ = reference_embeddings(mixed);
    if (!clip_reference_.defined()) clip_reference_ = mixed ? reference_ : reference_embeddings(true);
    std::vector<std::map<std::string, std::vector<double>>> values(methods_.size() + 1);
    for (int rep = 0; rep < o_.reps; ++rep) {
      const std::vector<StreamItem> items = draw_items(kind, candidates, rep);
      std::vector<std::string> texts;
      for (const auto& it : items) texts.push_back(it.text);
      const torch::Tensor text_emb = ev_.embed_texts(texts);
      add(values[0], score(real_row(items, mixed, rep), text_emb, texts, mixed, rep));
      for (size_t m = 0; m < methods_.size(); ++m) {
        Collected c;
        for (size_t i = 0; i < items.size(); ++i) {
          GenerationOptions g;
          g.sampler = methods_[m].sampler, g.steps = o_.steps, g.ddim = o_.ddim;
          g.guidance_scale = o_.guidance_scale, g.sampler_options = o_.sampler_options;
          g.sampler_options.on_step = nullptr;
          g.seed = mix(o_.seed, mix(rep, i));  // the same noise seed for every method
          const GeneratedMotion gm = generate_stream(*methods_[m].model, items[i].prompts, g);
          collect(c, gm.features.values, gm.first_frames, gm.n_frames, items[i].prompts);
          if (o_.on_progress) o_.on_progress(++done_, total, kind + " " + methods_[m].name);
        }
        add(values[m + 1], score(c, text_emb, texts, mixed, rep));
      }
    }
    std::vector<EvalRow> rows;
    for (size_t r = 0; r < values.size(); ++r) {
      EvalRow row;
      row.method = r == 0 ? "Real" : methods_[r - 1].name;
      for (auto& [key, v] : values[r]) row.metrics[key] = mean_interval(v);
      rows.push_back(row);
    }
    return rows;
  }

  // FID references: all real test pairs (stream "pairs") or all real test clips (segments of "mixed").
  torch::Tensor reference_embeddings(bool mixed) {
    std::vector<std::vector<float>> f;
    for (const Sample* s : mixed ? clips_ : pairs_) f.push_back(s->features);
    return ev_.embed_motions(f);
  }

  Collected real_row(const std::vector<StreamItem>& items, bool mixed, int rep) {
    Collected c;
    for (const auto& it : items) {
      if (!mixed) {
        const std::vector<int> n = {it.real->segments[0].n_frames, it.real->segments[1].n_frames};
        collect(c, as_double(it.real->features), {0, n[0]}, n, it.prompts);
        continue;
      }
      // No real "text_1, text_2" motion exists: the clips against their own texts, each as a segment.
      c.motions.push_back(it.real->features);
      c.own_texts.push_back(it.prompts[0].text);
      c.segments.push_back(it.real->features), c.segments.push_back(it.real2->features);
      c.segment_position.push_back(0), c.segment_position.push_back(1);
      add_plausibility(c, track_of(*it.real).joints, {0}, {it.real->n_frames()}, {it.prompts[0]});
      add_plausibility(c, track_of(*it.real2).joints, {0}, {it.real2->n_frames()}, {it.prompts[1]});
    }
    if (mixed && !pairs_.empty()) {  // transitions: the real frame-to-frame step inside clips
      std::mt19937_64 rng(mix(o_.seed, 2000 + rep));
      for (size_t i : draw(pairs_.size(), int(items.size()), rng)) {
        const Sample& p = *pairs_[i];
        const MotionTrack t = track_of(p);
        add_transitions(c, t, {0, p.segments[0].n_frames});
      }
    }
    return c;
  }

  void collect(Collected& c, const std::vector<double>& features, const std::vector<int>& first_frames,
               const std::vector<int>& n_frames, const std::vector<Prompt>& prompts) {
    c.motions.emplace_back(features.begin(), features.end());
    for (size_t i = 0; i < first_frames.size(); ++i) {
      c.segments.push_back(recanonicalised_segment(data_.skeleton, data_.fps, data_.feature_options, features,
                                                   data_.dim, first_frames[i], n_frames[i]));
      c.segment_position.push_back(int(std::min<size_t>(i, 1)));
    }
    const MotionTrack track = motion_track(data_.skeleton, data_.fps, features, data_.dim);
    add_transitions(c, track, first_frames);
    add_plausibility(c, track.joints, first_frames, n_frames, prompts);
  }

  // Jerk, foot skating, root speed and body motion inside each segment (never across a transition).
  void add_plausibility(Collected& c, const JointTrack& track, const std::vector<int>& first_frames,
                        const std::vector<int>& n_frames, const std::vector<Prompt>& prompts) {
    for (size_t i = 0; i < first_frames.size(); ++i) {
      const SegmentJerk j = segment_jerk(track, first_frames[i], n_frames[i]);
      if (j.values > 0) c.segment_jerk.push_back(j.mean), c.segment_jerk_peak.push_back(j.peak);
      const FootSkating f = foot_skating(track, feet_, data_.fps, first_frames[i], n_frames[i]);
      c.skating.skating += f.skating, c.skating.contact += f.contact;
      if (i < prompts.size()) {
        const std::string action = action_of(prompts[i].text);
        c.speed_by_action[action].push_back(mean_root_speed(track, data_.fps, first_frames[i], n_frames[i]));
        c.body_motion_by_action[action].push_back(body_motion(track, first_frames[i], n_frames[i]));
        if (!torso_.empty())
          c.torso_motion_by_action[action].push_back(body_motion(track, first_frames[i], n_frames[i], torso_));
      }
    }
  }

  void add_transitions(Collected& c, const MotionTrack& t, const std::vector<int>& first_frames) {
    for (double d : transition_distances(t.joints, first_frames)) c.td.push_back(d);
    for (double d : aligned_transition_distances(t.joints, first_frames, t.heading)) c.td_aligned.push_back(d);
    for (size_t i = 1; i < first_frames.size(); ++i)
      c.jerk_curves.push_back(jerk_curve(t.joints, jerk_window_start(first_frames[i], window_), window_));
  }

  std::map<std::string, double> score(const Collected& c, const torch::Tensor& text_emb,
                                      const std::vector<std::string>& texts, bool mixed, int rep) {
    std::map<std::string, double> v;
    const torch::Tensor emb = ev_.embed_motions(c.motions);
    const torch::Tensor segment_emb = ev_.embed_motions(c.segments);
    const torch::Tensor fid_emb = mixed ? segment_emb : emb;
    if (fid_emb.size(0) >= 2) v["fid"] = frechet_distance(fid_emb, reference_);
    // Segment FID against the real test clips on both streams (on mixed streams it is "fid"), and
    // split by position: the first segment (text alone) or the second (text after a past). Each
    // half has half the samples, so compare the halves with each other.
    if (!mixed && segment_emb.size(0) >= 2) v["fid_segments"] = frechet_distance(segment_emb, clip_reference_);
    for (int position : {0, 1}) {
      std::vector<int64_t> rows;
      for (size_t i = 0; i < c.segment_position.size(); ++i)
        if (c.segment_position[i] == position) rows.push_back(int64_t(i));
      if (rows.size() >= 2)
        v[position == 0 ? "fid_first" : "fid_second"] =
            frechet_distance(segment_emb.index_select(0, torch::tensor(rows)), clip_reference_);
    }
    // The mixed Real row scores single clips against their own texts.
    const std::vector<std::string>& keys = c.own_texts.empty() ? texts : c.own_texts;
    const torch::Tensor t = c.own_texts.empty() ? text_emb : ev_.embed_texts(c.own_texts);
    const auto r = r_precision(emb, t, o_.pool_size, 3, keys);
    v["r_top1"] = r[0], v["r_top2"] = r[1], v["r_top3"] = r[2];
    v["mm_dist"] = multimodal_distance(emb, t);
    v["diversity"] = diversity(emb, o_.diversity_pairs, mix(o_.seed, 500 + rep));
    if (!c.td.empty()) {
      v["td"] = mean_interval(c.td).mean;
      v["td_aligned"] = mean_interval(c.td_aligned).mean;
      const TransitionJerk j = transition_jerk(c.jerk_curves, gt_mean_jerk_);
      v["peak_jerk"] = j.peak_jerk, v["auj"] = j.area_under_jerk;
    }
    if (!c.segment_jerk.empty()) {
      v["seg_jerk"] = mean_interval(c.segment_jerk).mean;
      v["seg_jerk_peak"] = mean_interval(c.segment_jerk_peak).mean;
    }
    if (c.skating.contact > 0) v["skating"] = c.skating.ratio();
    for (const auto& [action, speeds] : c.speed_by_action) v["speed:" + action] = mean_interval(speeds).mean;
    for (const auto& [action, m] : c.body_motion_by_action) v["body_motion:" + action] = mean_interval(m).mean;
    for (const auto& [action, m] : c.torso_motion_by_action) v["torso_motion:" + action] = mean_interval(m).mean;
    return v;
  }

  static void add(std::map<std::string, std::vector<double>>& into, const std::map<std::string, double>& v) {
    for (const auto& [k, x] : v) into[k].push_back(x);
  }

  std::vector<std::string> foot_names() const {
    std::vector<std::string> n;
    for (int j : feet_) n.push_back(data_.skeleton.names.at(size_t(j)));
    return n;
  }

  MotionTrack track_of(const Sample& s) {
    return motion_track(data_.skeleton, data_.fps, as_double(s.features), data_.dim);
  }

  nlohmann::json setup_json() const {
    nlohmann::json methods = nlohmann::json::array();
    for (const auto& m : methods_)
      methods.push_back({{"name", m.name},
                         {"sampler", m.sampler},
                         {"past_frames", m.model->config.past_frames},
                         {"provenance", m.model->provenance}});
    return {{"dataset", data_.name},
            {"eval_split", split_name(data_.eval_split)},
            {"test_pairs", pairs_.size()},
            {"test_clips", clips_.size()},
            {"reps", o_.reps},
            {"samples", o_.samples},
            {"steps", o_.steps},
            {"ddim", o_.ddim},
            {"guidance", o_.guidance_scale},
            {"transition_frames", o_.sampler_options.transition_frames},
            {"inpaint_frames", o_.sampler_options.inpaint_frames},
            {"seed", o_.seed},
            {"pool_size", o_.pool_size},
            {"diversity_pairs", o_.diversity_pairs},
            {"jerk_window", window_},
            {"gt_mean_jerk", gt_mean_jerk_},
            {"foot_joints", foot_names()},
            {"evaluator",
             {{"dataset", ev_.dataset}, {"provenance", ev_.provenance}, {"test_retrieval", ev_.test_retrieval}}},
            {"methods", methods}};
  }

  MotionClipEvaluator& ev_;
  const Dataset& data_;
  const std::vector<EvalMethod>& methods_;
  const EvalOptions& o_;
  std::vector<const Sample*> pairs_, clips_;
  torch::Tensor reference_;
  torch::Tensor clip_reference_;  // every real test clip: the reference of every segment FID
  double gt_mean_jerk_ = 0;
  std::vector<int> feet_;
  std::vector<int> torso_;  // the root-to-head chain: the torso motion per action
  int window_ = 30;
  int64_t done_ = 0;
};

}  // namespace

bool is_pcmdm(const MotionModel& model) { return model.config.past_frames > 0; }

// Each model's own row samples with the registered sampler of its kind (TableRow::MdmBase or
// PcmdmBase); every TableRow::Plus sampler adds a "<model> + <name>" row.
std::vector<EvalMethod> paper_methods(MotionModel* mdm, MotionModel* pcmdm, const std::vector<std::string>& variants) {
  auto wanted = [&](const std::string& v) {
    return variants.empty() || std::find(variants.begin(), variants.end(), v) != variants.end();
  };
  std::vector<EvalMethod> out;
  for (auto [model, name, own_row] :
       {std::tuple<MotionModel*, std::string, TableRow>{mdm, "MDM", TableRow::MdmBase},
        std::tuple<MotionModel*, std::string, TableRow>{pcmdm, "PCMDM", TableRow::PcmdmBase}}) {
    if (!model) continue;
    for (const SamplerInfo& s : sampler_catalogue())
      if (s.table_row == own_row && wanted("base")) out.push_back({name, model, s.name});
    for (const SamplerInfo& s : sampler_catalogue())
      if (s.table_row == TableRow::Plus && wanted(s.name)) out.push_back({name + " + " + s.name, model, s.name});
  }
  return out;
}

MotionTrack motion_track(const Skeleton& skeleton, double fps, const std::vector<double>& features, int dim) {
  Features f;
  f.dim = dim;
  f.n_frames = int(features.size() / size_t(dim));
  f.values = features;
  const DecodedMotion decoded = decode_features(skeleton, std::move(f), fps);
  const Skeleton& s = decoded.skeleton;
  const Motion& m = decoded.motion;
  MotionTrack t;
  t.joints = joint_track(s, m);  // double precision (the decoded joints are float, as written to files)
  const FeatureOptions robust{HeadingMode::Robust, false};
  for (int frame = 0; frame < m.n_frames; ++frame) {
    const Mat3 h = canonical_heading(s, m.slice(frame, 1), robust);  // = rotation about +Y by the yaw
    t.heading.push_back(std::atan2(h[2], h[0]));
  }
  return t;
}

std::vector<float> recanonicalised_segment(const Skeleton& skeleton, double fps, const FeatureOptions& options,
                                           const std::vector<double>& features, int dim, int first, int n) {
  Features f;
  f.dim = dim;
  f.n_frames = int(features.size() / size_t(dim));
  f.values = features;
  const Motion m = features_to_motion(skeleton, f, fps);
  const Features seg = motion_to_features(skeleton, m.slice(first, n), options);
  return {seg.values.begin(), seg.values.end()};
}

EvalReport run_evaluation(MotionClipEvaluator& evaluator, const Dataset& data, const std::vector<EvalMethod>& methods,
                          const EvalOptions& options) {
  check_input(options.reps >= 1, "--reps", "must be at least 1");
  check_input(options.samples >= 2, "--samples", "must be at least 2");
  check_input(evaluator.feature_dim() == data.dim, "--evaluator",
              "was trained on features of size " + std::to_string(evaluator.feature_dim()) + ", the data has " +
                  std::to_string(data.dim));
  check_input(std::abs(evaluator.fps - data.fps) < 1e-6, "--evaluator", "was trained at another frame rate");
  for (const EvalMethod& m : methods) {
    check_input(m.model->config.feature_dim == data.dim, m.name, "the model's features do not match the data");
    check_input(std::abs(m.model->fps - data.fps) < 1e-6, m.name, "the model runs at another frame rate than the data");
    check_input(m.model->skeleton.n_joints() == data.skeleton.n_joints(), m.name, "the model has another skeleton");
  }
  return Evaluation(evaluator, data, methods, options).run();
}

}  // namespace pcmdm
