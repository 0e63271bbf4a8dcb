#include "train/training_set.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "data/bandai_text.h"
#include "motion/features.h"
#include "motion/joint_track.h"
#include "motion/mirror.h"
#include "util/error.h"

namespace pcmdm {

TrainBatch TrainBatch::to(torch::Device device) const {
  auto move = [&](const SegmentBatch& s) {
    SegmentBatch m = s;
    if (s.rows() == 0) return m;
    m.x0 = s.x0.to(device);
    m.mask = s.mask.to(device);
    m.lengths = s.lengths.to(device);
    return m;
  };
  TrainBatch b{move(first), move(second), pair_rows.defined() ? pair_rows.to(device) : pair_rows};
  return b;
}

namespace {
// What the sample's raw (unnormalised) features show of its motion: each segment's largest joint
// sweep (largest_joint_motion, m) and the settled peak of the whole sample (settled_peak_frame).
struct SampleShape {
  std::vector<double> sweeps;
  int peak = -1;
};

SampleShape sample_shape(const Dataset& dataset, const Sample& sample) {
  Features f;
  f.dim = dataset.dim;
  f.n_frames = sample.n_frames();
  f.values.assign(sample.features.begin(), sample.features.end());
  const JointTrack track = joint_track(dataset.skeleton, features_to_motion(dataset.skeleton, f, dataset.fps));
  SampleShape out;
  int first = 0;
  for (const Segment& seg : sample.segments) {
    out.sweeps.push_back(largest_joint_motion(track, first, seg.n_frames));
    first += seg.n_frames;
  }
  out.peak = settled_peak_frame(track, 0, f.n_frames);
  return out;
}

// Per sample: its stillest segment's sweep as a share of the take's typical action sweep, the upper
// quartile of the sweeps of every segment cut from the same take (its source) among `samples`; 1
// for a take that never moves. A quartile, not the largest: a take whose gesture is small can hold
// one large move (stepping into place), and a maximum would call all its gestures still.
std::vector<double> least_sweep_shares(const std::vector<const Sample*>& samples,
                                       const std::vector<SampleShape>& shapes) {
  std::vector<double> least(samples.size());
  std::map<std::string, std::vector<double>> take_sweeps;
  for (size_t i = 0; i < samples.size(); ++i) {
    const std::vector<double>& sweeps = shapes[i].sweeps;
    least[i] = *std::min_element(sweeps.begin(), sweeps.end());
    std::vector<double>& all = take_sweeps[samples[i]->source];
    all.insert(all.end(), sweeps.begin(), sweeps.end());
  }
  std::map<std::string, double> typical;
  for (auto& [take, sweeps] : take_sweeps) {
    const size_t k = (sweeps.size() * 3) / 4;
    std::nth_element(sweeps.begin(), sweeps.begin() + std::ptrdiff_t(k), sweeps.end());
    typical[take] = sweeps[k];
  }
  for (size_t i = 0; i < samples.size(); ++i) {
    const double reference = typical[samples[i]->source];
    least[i] = reference > 0 ? std::min(1.0, least[i] / reference) : 1.0;
  }
  return least;
}
}  // namespace

TrainingSet::TrainingSet(const Dataset& dataset, SampleSource source, uint64_t seed, Split split, bool mirror,
                         const std::vector<float>& std)
    : dim_(dataset.dim), min_len_(dataset.min_len), max_len_(dataset.max_len), seed_(seed) {
  check_input(dataset.dim > 0 && int(dataset.mean.size()) == dataset.dim && int(dataset.std.size()) == dataset.dim,
              "dataset " + dataset.name,
              "has no normalisation statistics for its " + std::to_string(dataset.dim) + " feature dimensions");
  std::vector<const Sample*> chosen;
  auto take = [&](const std::vector<Sample>& samples) {
    for (const Sample& s : samples)
      if (s.split == split) chosen.push_back(&s);
  };
  if (source != SampleSource::Pairs) take(dataset.clips);
  if (source != SampleSource::Clips) take(dataset.pairs);
  std::vector<SampleShape> shapes;
  for (const Sample* s : chosen) shapes.push_back(sample_shape(dataset, *s));
  const std::vector<double> shares = least_sweep_shares(chosen, shapes);
  for (size_t i = 0; i < chosen.size(); ++i) {
    items_.push_back({chosen[i]->features, chosen[i]->segments, shares[i], shapes[i].peak});
    items_.back().cut = items_.back().segments[0].n_frames;
  }
  if (mirror && !chosen.empty()) add_mirror_images(dataset);
  check_input(std.empty() || int(std.size()) == dim_, "dataset " + dataset.name,
              "the normalisation's std has " + std::to_string(std.size()) + " values for " + std::to_string(dim_) +
                  " features");
  const std::vector<float>& sd = std.empty() ? dataset.std : std;
  for (Item& item : items_) dataset.normalise(item.features.data(), int(item.features.size() / size_t(dim_)), sd);
  check_input(!items_.empty(), "dataset " + dataset.name,
              std::string("its ") + split_name(split) + " split has no " +
                  (source == SampleSource::Clips   ? "clips"
                   : source == SampleSource::Pairs ? "pairs"
                                                   : "samples") +
                  " to train on");
  min_segment_frames_ = items_[0].segments[0].n_frames;
  for (const Item& item : items_)
    for (const Segment& seg : item.segments) {
      check_input(!seg.texts.empty(), "dataset " + dataset.name, "a training segment has no text");
      min_segment_frames_ = std::min(min_segment_frames_, seg.n_frames);
    }
  balance_texts(0.0);
}

// Every sample once more, mirrored left to right with its texts ("walk to the left" becomes
// "walk to the right"): the reflections come from the samples themselves (motion/mirror.h).
void TrainingSet::add_mirror_images(const Dataset& dataset) {
  check_input(dataset.feature_options.heading == HeadingMode::Robust, "mirror",
              "needs samples canonicalised by the body's own heading (data set " + dataset.name +
                  " uses another, so its mirror images would not face forward)");
  MirrorFinder finder(dataset.skeleton, "mirror (data set " + dataset.name + ")");
  for (const Item& item : items_) finder.add(item.features.data(), int(item.features.size() / size_t(dim_)), 4);
  const Mirror mirror = finder.build();
  const size_t originals = items_.size();
  for (size_t i = 0; i < originals; ++i) {
    Item image;
    image.features.resize(items_[i].features.size());
    for (size_t row = 0; row < image.features.size(); row += size_t(dim_))
      mirror_frame(mirror, &items_[i].features[row], &image.features[row]);
    image.segments = items_[i].segments;
    image.least_sweep_share = items_[i].least_sweep_share;
    image.peak = items_[i].peak;
    image.cut = items_[i].cut;
    for (Segment& seg : image.segments)
      for (std::string& text : seg.texts) text = mirror_text(text);
    items_.push_back(std::move(image));
  }
}

void TrainingSet::balance_texts(double alpha) {
  check_input(alpha >= 0.0 && alpha <= 1.0, "balance_texts", "must be in [0, 1], got " + std::to_string(alpha));
  balance_alpha_ = alpha;
  build_pool();
}

void TrainingSet::leave_out_still(double share) {
  check_input(std::isfinite(share) && share >= 0.0 && share < 1.0, "still_below",
              "must be in [0, 1) (a share of the take's typical sweep; 0 = off), got " + std::to_string(share));
  const double before = still_below_;
  still_below_ = share;
  if (kept() == 0) {
    still_below_ = before;
    fail_input("still_below", "leaves out every training sample");
  }
  build_pool();
}

void TrainingSet::align_one_shot(const std::set<std::string>& actions, int lead) {
  check_input(lead >= 1, "one_shot_lead", "must be at least 1 frame, got " + std::to_string(lead));
  std::map<std::string, int64_t> found;
  for (const Item& item : items_) ++found[action_of(item.segments[0].texts[0])];
  for (const std::string& a : actions)
    check_input(found.count(a) > 0, "one_shot_actions",
                "no training sample is of the action \"" + a + "\" (an action is a text up to its first comma)");
  // The cut each pair gets: its peak `lead` frames into segment 2 when both segments keep
  // min_len..max_len frames; -1 leaves it out. Pairs of other actions keep their own cut.
  std::vector<int> cuts(items_.size());
  for (size_t i = 0; i < items_.size(); ++i) {
    const Item& item = items_[i];
    cuts[i] = item.cut;
    if (item.segments.size() != 2 || actions.count(action_of(item.segments[0].texts[0])) == 0) continue;
    const int total = item.segments[0].n_frames + item.segments[1].n_frames, n1 = item.peak - lead;
    const bool fits =
        item.peak >= 0 && n1 >= min_len_ && n1 <= max_len_ && total - n1 >= min_len_ && total - n1 <= max_len_;
    cuts[i] = fits ? n1 : -1;
  }
  std::vector<bool> before(items_.size());
  for (size_t i = 0; i < items_.size(); ++i) before[i] = items_[i].unaligned, items_[i].unaligned = cuts[i] < 0;
  if (kept() == 0) {
    for (size_t i = 0; i < items_.size(); ++i) items_[i].unaligned = before[i];
    fail_input("one_shot_actions", "leaves out every training sample");
  }
  for (size_t i = 0; i < items_.size(); ++i) {
    Item& item = items_[i];
    if (item.unaligned || item.segments.size() != 2) continue;
    const int total = item.segments[0].n_frames + item.segments[1].n_frames;
    item.segments[0].n_frames = cuts[i];
    item.segments[1].n_frames = total - cuts[i];
  }
  for (const Item& item : items_)
    for (const Segment& seg : item.segments) min_segment_frames_ = std::min(min_segment_frames_, seg.n_frames);
  build_pool();
}

std::map<std::string, std::pair<int64_t, int64_t>> TrainingSet::left_out_by_action() const {
  std::map<std::string, std::pair<int64_t, int64_t>> out;
  for (int64_t i = 0; i < size(); ++i) {
    auto& [left, all] = out[action_of(items_[size_t(i)].segments[0].texts[0])];
    left += !kept_item(i);
    ++all;
  }
  return out;
}

int64_t TrainingSet::kept() const {
  int64_t n = 0;
  for (int64_t i = 0; i < size(); ++i) n += kept_item(i);
  return n;
}

void TrainingSet::build_pool() {
  std::map<std::string, int64_t> count;
  for (int64_t i = 0; i < size(); ++i)
    if (kept_item(i)) ++count[items_[size_t(i)].segments[0].texts[0]];
  int64_t most = 0;
  for (const auto& [text, n] : count) most = std::max(most, n);
  pool_.clear();
  for (int64_t i = 0; i < size(); ++i) {
    if (!kept_item(i)) continue;
    const double share = double(most) / double(count[items_[size_t(i)].segments[0].texts[0]]);
    const int64_t repeats = std::max<int64_t>(1, std::llround(std::pow(share, balance_alpha_)));
    pool_.insert(pool_.end(), size_t(repeats), i);
  }
  cached_epoch_ = -1;
}

int64_t TrainingSet::item_at(int64_t k) {
  const int64_t n = epoch_size(), epoch = k / n;
  if (epoch != cached_epoch_) {  // Fisher-Yates with a generator owned by (seed, epoch)
    TrainRng rng(seed_ ^ (0x5851f42d4c957f2dULL * uint64_t(epoch + 1)));
    order_ = pool_;
    for (int64_t i = n - 1; i > 0; --i) std::swap(order_[size_t(i)], order_[rng.below(uint64_t(i + 1))]);
    cached_epoch_ = epoch;
  }
  return order_[size_t(k % n)];
}

SegmentBatch TrainingSet::pad(const std::vector<const Item*>& rows, const std::vector<size_t>& phrasings,
                              int segment) const {
  SegmentBatch b;
  const int64_t count = int64_t(rows.size());
  int64_t longest = 0;
  for (const Item* it : rows) longest = std::max<int64_t>(longest, it->segments[size_t(segment)].n_frames);
  std::vector<float> x(size_t(count * longest * dim_), 0.f);
  std::vector<int64_t> lengths;
  for (int64_t r = 0; r < count; ++r) {
    const Item& it = *rows[size_t(r)];
    int offset = 0;
    for (int s = 0; s < segment; ++s) offset += it.segments[size_t(s)].n_frames;
    const Segment& seg = it.segments[size_t(segment)];
    std::memcpy(&x[size_t(r * longest * dim_)], &it.features[size_t(offset) * size_t(dim_)],
                sizeof(float) * size_t(seg.n_frames) * size_t(dim_));
    lengths.push_back(seg.n_frames);
    b.texts.push_back(seg.texts[phrasings[size_t(r)]]);
  }
  b.x0 = torch::tensor(x).view({count, longest, dim_});
  b.lengths = torch::tensor(lengths, torch::kInt64);
  b.mask = torch::arange(longest, torch::kInt64).unsqueeze(0) < b.lengths.unsqueeze(1);
  return b;
}

BatchPlan TrainingSet::plan(int64_t step, int batch_size, TrainRng& rng) {
  BatchPlan p;
  for (int i = 0; i < batch_size; ++i) {
    const int64_t item = item_at(step * batch_size + i);
    if (items_[size_t(item)].segments.size() >= 2) p.pair_rows.push_back(i);
    p.items.push_back(item);
  }
  // One phrasing at random per segment: all of segment 1 first, then segment 2 of the pairs.
  for (const int64_t item : p.items)
    p.phrasing_first.push_back(rng.below(items_[size_t(item)].segments[0].texts.size()));
  for (const int64_t row : p.pair_rows)
    p.phrasing_second.push_back(rng.below(items_[size_t(p.items[size_t(row)])].segments[1].texts.size()));
  return p;
}

TrainBatch TrainingSet::materialise(const BatchPlan& plan, int64_t row_begin, int64_t row_end) const {
  std::vector<const Item*> rows, pairs;
  std::vector<size_t> phrasings_first(plan.phrasing_first.begin() + row_begin, plan.phrasing_first.begin() + row_end),
      phrasings_second;
  std::vector<int64_t> pair_rows;
  for (int64_t r = row_begin; r < row_end; ++r) rows.push_back(&items_[size_t(plan.items[size_t(r)])]);
  for (size_t k = 0; k < plan.pair_rows.size(); ++k) {
    const int64_t r = plan.pair_rows[k];
    if (r < row_begin || r >= row_end) continue;
    pair_rows.push_back(r - row_begin);
    pairs.push_back(&items_[size_t(plan.items[size_t(r)])]);
    phrasings_second.push_back(plan.phrasing_second[k]);
  }
  TrainBatch b;
  b.first = pad(rows, phrasings_first, 0);
  if (!pairs.empty()) b.second = pad(pairs, phrasings_second, 1);
  b.pair_rows = torch::tensor(pair_rows, torch::kInt64);
  return b;
}

TrainBatch TrainingSet::batch(int64_t step, int batch_size, TrainRng& rng) {
  const BatchPlan p = plan(step, batch_size, rng);
  return materialise(p, 0, p.rows());
}

int64_t TrainingSet::longest_first(const BatchPlan& plan) const {
  int64_t longest = 0;
  for (const int64_t item : plan.items) longest = std::max<int64_t>(longest, items_[size_t(item)].segments[0].n_frames);
  return longest;
}

int64_t TrainingSet::longest_second(const BatchPlan& plan) const {
  int64_t longest = 0;
  for (const int64_t row : plan.pair_rows)
    longest = std::max<int64_t>(longest, items_[size_t(plan.items[size_t(row)])].segments[1].n_frames);
  return longest;
}

std::vector<std::string> all_texts(const Dataset& dataset) {
  std::vector<std::string> texts;
  for (const auto* samples : {&dataset.clips, &dataset.pairs})
    for (const Sample& s : *samples)
      for (const Segment& seg : s.segments) texts.insert(texts.end(), seg.texts.begin(), seg.texts.end());
  return texts;
}

}  // namespace pcmdm
