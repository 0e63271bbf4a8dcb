#pragma once
// A prepared dataset held in memory: motion features (3 + 6J per frame, unnormalised), the texts of
// each segment, the split, and the normalisation statistics of the train split. Single clips train
// plain MDM; pairs (two adjacent segments canonicalised as one clip) train PCMDM's past condition.
// See docs/DATA.md.
#include <cstdint>
#include <string>
#include <vector>

#include "motion/features.h"
#include "motion/skeleton.h"

namespace pcmdm {

enum class Split { Train, Val, Test };
const char* split_name(Split s);  // "train", "val", "test"
Split parse_split(const std::string& name, const std::string& where);

struct Segment {
  int n_frames = 0;
  std::vector<std::string> texts;  // several phrasings of the same instruction; texts[0] is canonical
};

struct Sample {
  std::string source;  // the file (or sequence id) it was cut from
  Split split = Split::Train;
  int first_frame = 0;  // where it starts in the source, at the dataset's fps
  std::vector<Segment> segments;
  // sum(n_frames) x dim, row-major, canonicalised as ONE clip by its first frame: later segments
  // keep the first segment's frame. Any prefix of a sample is still canonical.
  std::vector<float> features;

  int n_frames() const;
  const float* frame(int t, int dim) const { return features.data() + size_t(t) * dim; }
};

// A source file/sequence and its length, for the summary (samples may overlap in a source).
struct Source {
  std::string name;
  Split split = Split::Train;
  int n_frames = 0;
};

struct Dataset {
  std::string name;  // "bandai", "babel", "bvh"
  double fps = 30.0;
  Skeleton skeleton;
  FeatureOptions feature_options;
  int dim = 0;       // 3 + 6J
  int min_len = 15;  // every segment of every sample has min_len..max_len frames
  int max_len = 90;
  Split eval_split = Split::Test;  // what evaluation reports on (BABEL: val, its public split)
  std::vector<float> mean, std;    // per dimension, over the train clips; std floored to 1
  std::vector<Sample> clips;       // one segment each, min_len..max_len frames
  std::vector<Sample> pairs;       // two segments each, both min_len..max_len frames
  std::vector<Source> sources;
  std::vector<std::string> warnings;  // inputs skipped while preparing, one line each

  // z = (x - mean) / std and back, in place, on rows of `dim` floats.
  void normalise(float* rows, int n_frames) const;
  // The same with another per-feature deviation in place of `std` (a run's floored one).
  void normalise(float* rows, int n_frames, const std::vector<float>& with_std) const;
  void denormalise(float* rows, int n_frames) const;
};

// Mean and std per dimension over the frames of the train clips (the train pairs if there are no
// train clips; every sample, with a warning, if there is no train split); a std below 1e-5
// (a constant dimension) becomes 1, so normalising never divides by ~0.
void compute_normalisation(Dataset& dataset);

struct Tally {
  int count = 0;
  int64_t frames = 0;
  void add(int64_t n_frames) { ++count, frames += n_frames; }
};

struct SplitCounts {
  Tally sources, clips, pairs;
};

struct DatasetSummary {
  SplitCounts per_split[3];  // indexed by Split
  SplitCounts total;
  int vocabulary = 0;  // distinct lower-case words over all texts
  double hours(int64_t frames, double fps) const { return frames / fps / 3600.0; }
};

DatasetSummary summarise(const Dataset& dataset);
std::string format_summary(const Dataset& dataset);  // a small table, several lines

// The distinct lower-case words (letters, digits, apostrophes) of all texts, sorted.
std::vector<std::string> text_vocabulary(const Dataset& dataset);

}  // namespace pcmdm
