#include "eval/evaluator_training.h"

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>

#include "data/windows.h"
#include "eval/metrics.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"

namespace pcmdm {
namespace {

std::vector<std::string> all_texts(const Dataset& data) {
  std::vector<std::string> texts;
  for (const auto* set : {&data.clips, &data.pairs})
    for (const Sample& s : *set)
      for (const Segment& seg : s.segments) texts.insert(texts.end(), seg.texts.begin(), seg.texts.end());
  return texts;
}

int longest_words(const std::vector<std::string>& texts) {
  size_t n = 1;
  for (const auto& t : texts) n = std::max(n, WordTokenizer::split_words(t).size());
  return int(n);
}

torch::Tensor normalised_features(const Sample& s, const MotionClipEvaluator& ev) {
  const int64_t D = ev.feature_dim(), T = s.n_frames();
  const torch::Tensor f = torch::tensor(s.features).view({T, D});
  return (f - torch::tensor(ev.mean).view({1, D})) / torch::tensor(ev.std).view({1, D});
}

uint64_t step_seed(uint64_t seed, int step) {
  return seed * 0x9E3779B97F4A7C15ull + uint64_t(step) * 0xBF58476D1CE4E5B9ull + 1;
}

}  // namespace

std::string joined_text(const Sample& sample) {
  std::string text;
  for (const Segment& seg : sample.segments) text += (text.empty() ? "" : ", ") + seg.texts.at(0);
  return text;
}

MotionClipEvaluator new_evaluator(const Dataset& data, const MotionClipConfig& config, uint64_t seed) {
  check_input(!data.clips.empty() || !data.pairs.empty(), data.name, "the data set has no samples");
  const std::vector<std::string> texts = all_texts(data);
  // Pairs join two texts: room for twice the longest one (plus slack).
  WordTokenizer tokenizer = WordTokenizer::build(texts, 2 * longest_words(texts) + 2);
  MotionClipConfig c = config;
  c.feature_dim = data.dim;
  c.max_frames = std::max(c.max_frames, 2 * data.max_len);
  torch::manual_seed(seed);
  MotionClipEvaluator ev;
  ev.net = MotionClip(c, std::move(tokenizer));
  ev.mean = data.mean, ev.std = data.std;
  ev.fps = data.fps;
  ev.dataset = data.name;
  return ev;
}

EvaluatorTrainer::EvaluatorTrainer(const Dataset& data, std::string out_dir, EvaluatorTrainingOptions options,
                                   bool resume)
    : data_(data), out_dir_(std::move(out_dir)), options_(std::move(options)) {
  check_input(options_.steps >= 1, "--steps", "must be at least 1");
  check_input(options_.batch >= 2, "--batch", "must be at least 2 (contrastive learning needs negatives)");
  for (const Sample& s : data_.pairs)
    if (s.split == Split::Train) pairs_.push_back(&s);
  for (const Sample& s : data_.clips)
    if (s.split == Split::Train) clips_.push_back(&s);
  check_input(!pairs_.empty() || !clips_.empty(), data_.name, "no training samples in the train split");

  const std::string state_path = out_dir_ + "/train_state.json";
  if (resume) {
    check_input(file_exists(state_path), out_dir_, "nothing to resume (no train_state.json)");
    evaluator_ = MotionClipEvaluator::load(out_dir_, options_.device);
    check_input(evaluator_.feature_dim() == data_.dim, out_dir_, "the evaluator was trained on other features");
    const nlohmann::json state = read_json_file(state_path);
    step_ = state.at("step");
    options_.seed = state.value("seed", options_.seed);
    std::istringstream log(file_exists(out_dir_ + "/loss.tsv") ? read_file(out_dir_ + "/loss.tsv") : "");
    std::string line;
    std::getline(log, line);  // header
    int s;
    double l;
    while (log >> s >> l)
      if (s <= step_) losses_.emplace_back(s, l);
  } else {
    evaluator_ = new_evaluator(data_, options_.config, options_.seed);
    evaluator_.net->to(options_.device);
  }
  optimizer_ = std::make_unique<torch::optim::AdamW>(
      evaluator_.net->parameters(), torch::optim::AdamWOptions(options_.lr).weight_decay(options_.weight_decay));
  if (resume && file_exists(out_dir_ + "/optimizer.pt")) torch::load(*optimizer_, out_dir_ + "/optimizer.pt");
}

EvaluatorTrainer::~EvaluatorTrainer() = default;

EvaluatorTrainer::Batch EvaluatorTrainer::draw_batch(int step) const {
  std::mt19937_64 rng(step_seed(options_.seed, step));
  Batch b;
  for (int i = 0; i < options_.batch; ++i) {
    const bool pair = clips_.empty() || (!pairs_.empty() && double(rng() % 1000) < 1000 * options_.pair_fraction);
    const auto& pool = pair ? pairs_ : clips_;
    const Sample& s = *pool[rng() % pool.size()];
    std::string text;
    for (const Segment& seg : s.segments) text += (text.empty() ? "" : ", ") + seg.texts[rng() % seg.texts.size()];
    b.motions.push_back(normalised_features(s, evaluator_));
    b.texts.push_back(text);
    b.keys.push_back(joined_text(s));
  }
  return b;
}

double EvaluatorTrainer::step() {
  torch::manual_seed(step_seed(options_.seed, step_) ^ 0x5555);  // dropout: reproducible on resume
  const Batch b = draw_batch(step_);
  MotionClipImpl& net = *evaluator_.net;
  net.train();
  auto [x, mask] = pad_motions(b.motions);
  const torch::Tensor motion = net.encode_motion(x.to(net.device()), mask.to(net.device()));
  const torch::Tensor text = net.encode_text(b.texts);
  const torch::Tensor loss = net.contrastive_loss(motion, text, b.keys);
  optimizer_->zero_grad();
  loss.backward();
  optimizer_->step();
  const double value = loss.item<double>();
  losses_.emplace_back(++step_, value);
  return value;
}

void EvaluatorTrainer::save_checkpoint() {
  make_directories(out_dir_);
  double recent = 0;
  const size_t n = std::min<size_t>(losses_.size(), 50);
  for (size_t i = losses_.size() - n; i < losses_.size(); ++i) recent += losses_[i].second / double(n);
  evaluator_.provenance = {{"steps", step_},
                           {"batch", options_.batch},
                           {"lr", options_.lr},
                           {"weight_decay", options_.weight_decay},
                           {"seed", options_.seed},
                           {"final_loss", recent},
                           {"dataset", data_.name},
                           {"train_pairs", pairs_.size()},
                           {"train_clips", clips_.size()}};
  evaluator_.save(out_dir_);
  const std::string tmp = out_dir_ + "/optimizer.pt.tmp";
  torch::save(*optimizer_, tmp);
  std::filesystem::rename(tmp, out_dir_ + "/optimizer.pt");
  std::string log = "step\tloss\n";
  for (const auto& [s, l] : losses_) log += std::to_string(s) + "\t" + std::to_string(l) + "\n";
  write_file_atomic(out_dir_ + "/loss.tsv", log);
  write_file_atomic(out_dir_ + "/train_state.json",
                    nlohmann::json{{"step", step_}, {"seed", options_.seed}, {"steps", options_.steps}}.dump(2) + "\n");
}

nlohmann::json evaluate_retrieval(MotionClipEvaluator& evaluator, const Dataset& data, Split split, uint64_t seed) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, set] : {std::pair<const char*, const std::vector<Sample>*>{"pairs", &data.pairs},
                                  std::pair<const char*, const std::vector<Sample>*>{"clips", &data.clips}}) {
    std::vector<const Sample*> samples;
    for (const Sample& s : *set)
      if (s.split == split) samples.push_back(&s);
    if (samples.size() < 2) continue;
    std::mt19937_64 rng(seed);
    for (size_t i = samples.size() - 1; i > 0; --i) std::swap(samples[i], samples[rng() % (i + 1)]);
    std::vector<std::vector<float>> features;
    std::vector<std::string> texts;
    for (const Sample* s : samples) features.push_back(s->features), texts.push_back(joined_text(*s));
    const torch::Tensor m = evaluator.embed_motions(features), t = evaluator.embed_texts(texts);
    const auto r = r_precision(m, t, 32, 3, texts);
    out[name] = {{"count", samples.size()}, {"top1", r[0]}, {"top2", r[1]}, {"top3", r[2]}};
  }
  return out;
}

}  // namespace pcmdm
