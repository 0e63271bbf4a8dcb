#pragma once
// BABEL frame labels -> single segments and segment pairs, as TEACH / PCMDM build them
// (docs/DATA.md):
//   1. segments [floor(start_t * fps), min(floor(end_t * fps), T)) sorted by start (then end)
//      (floor with a 1e-6 frame tolerance, so decimal times land on the frame they name);
//   2. t-pose / a-pose segments dropped;
//   3. a pair (A, B) for every two segments where B overlaps or touches A's end
//      (A.start < B.start <= A.end < B.end);
//   4. a segment labelled "transition" between two others, A before it and B after it, makes a
//      triple: A up to the transition's start, then the transition's frames prepended to B;
//   5. an overlap of the two parts is split at its midpoint;
//   6. pairs whose parts are min_len..max_len frames each are kept (duplicates once).
// Single segments are the non-pose, non-transition segments of at least min_len frames.
#include <string>
#include <vector>

namespace pcmdm {

struct BabelLabel {
  std::string proc_label, raw_label;
  double start_t = 0, end_t = 0;  // seconds
};

struct BabelSequence {
  std::string id;                  // the key in the JSON map
  std::string feat_p;              // AMASS .npz path, relative to the BABEL root
  double duration = 0;             // "dur", seconds
  bool has_frame_labels = false;   // frame_ann is not null
  std::vector<BabelLabel> labels;  // frame_ann.labels
};

struct BabelParseReport {
  std::vector<std::string> skipped;  // entries or labels that were malformed, one line each
};

// A BABEL train.json / val.json: a map from sequence id to {feat_p, dur, frame_ann, ...}. A file
// that is not such a map throws BadInput; a malformed entry or label is skipped and reported.
std::vector<BabelSequence> parse_babel_json(const std::string& text, const std::string& where,
                                            BabelParseReport* report = nullptr);

struct BabelSpan {
  int first = 0, n_frames = 0;
  std::vector<std::string> texts;  // proc_label, then raw_label when it differs
};

struct BabelPair {
  BabelSpan a, b;  // adjacent: b.first == a.first + a.n_frames
  bool through_transition = false;
};

struct BabelPlan {
  std::vector<BabelSpan> segments;  // single segments (may be longer than max_len)
  std::vector<BabelPair> pairs;
};

BabelPlan plan_babel_sequence(const std::vector<BabelLabel>& labels, double fps, int n_frames, int min_len,
                              int max_len);

// Lower-cased, trimmed label; "t-pose", "t pose", "tpose", "a-pose", "a pose", "apose" are poses.
bool is_pose_label(const std::string& proc_label);
bool is_transition_label(const std::string& proc_label);

}  // namespace pcmdm
