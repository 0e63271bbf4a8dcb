// BABEL annotations and the TEACH / PCMDM pair builder (see babel.h for the rules).
#include "data/babel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "util/error.h"

namespace pcmdm {

namespace {

using nlohmann::json;

// Real BABEL sequences have at most a few dozen frame labels; pairing is cubic in their number.
constexpr size_t kMaxLabelsPerSequence = 1000;

std::string normalise_label(const std::string& s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// A label's frames, half-open: [first, end).
struct Interval {
  int first = 0, end = 0;
  std::vector<std::string> texts;
  bool transition = false;
  int order = 0;  // position in the file, to keep sorting deterministic
};

// b overlaps or touches a's end and reaches beyond it: the BABEL "after" relation.
bool follows(const Interval& a, const Interval& b) { return a.first < b.first && b.first <= a.end && a.end < b.end; }

BabelSpan span(int first, int end, const std::vector<std::string>& texts) { return {first, end - first, texts}; }

// Where a pair of a and b is cut, before any text is copied: [first, cut) and [cut, end).
struct BabelCut {
  int first = 0, cut = 0, end = 0;
  bool through_transition = false;
};

// Two parts meeting at `cut`; an overlap of a and b is split at its midpoint.
BabelCut split_at_midpoint(const Interval& a, const Interval& b) {
  return {a.first, b.first < a.end ? (b.first + a.end) / 2 : a.end, b.end, false};
}

BabelCut through_transition(const Interval& a, const Interval& t, const Interval& b) {
  if (a.end > b.first) return split_at_midpoint(a, b);  // a and b overlap anyway: the transition does not matter
  return {a.first, t.first, b.end, true};
}

}  // namespace

bool is_pose_label(const std::string& proc_label) {
  static const std::set<std::string> poses = {"t-pose", "t pose", "tpose", "a-pose", "a pose", "apose"};
  return poses.count(normalise_label(proc_label)) > 0;
}

bool is_transition_label(const std::string& proc_label) { return normalise_label(proc_label) == "transition"; }

std::vector<BabelSequence> parse_babel_json(const std::string& text, const std::string& where,
                                            BabelParseReport* report) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    fail_input(where, std::string("not valid JSON: ") + e.what());
  }
  check_input(root.is_object(), where, "expected a JSON object mapping sequence ids to annotations");
  auto skip = [&](const std::string& what) {
    if (report) report->skipped.push_back(where + ": " + what);
  };
  std::vector<BabelSequence> out;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const json& e = it.value();
    BabelSequence s;
    s.id = it.key();
    if (!e.is_object() || !e.contains("feat_p") || !e["feat_p"].is_string()) {
      skip("sequence " + s.id + ": no feat_p");
      continue;
    }
    s.feat_p = e["feat_p"].get<std::string>();
    if (e.contains("dur") && e["dur"].is_number()) s.duration = e["dur"].get<double>();
    const json* frame_ann = e.contains("frame_ann") ? &e["frame_ann"] : nullptr;
    if (frame_ann && !frame_ann->is_null()) {
      if (!frame_ann->is_object() || !frame_ann->contains("labels") || !(*frame_ann)["labels"].is_array()) {
        skip("sequence " + s.id + ": frame_ann has no labels array");
        continue;
      }
      const json& labels = (*frame_ann)["labels"];
      if (labels.size() > kMaxLabelsPerSequence) {
        skip("sequence " + s.id + ": more than " + std::to_string(kMaxLabelsPerSequence) + " frame labels");
        continue;
      }
      s.has_frame_labels = true;
      for (size_t k = 0; k < labels.size(); ++k) {
        const json& l = labels[k];
        const bool ok = l.is_object() && l.contains("start_t") && l["start_t"].is_number() && l.contains("end_t") &&
                        l["end_t"].is_number() && l.contains("proc_label") && l["proc_label"].is_string();
        BabelLabel b;
        if (ok) {
          b.proc_label = trimmed(l["proc_label"].get<std::string>());
          if (l.contains("raw_label") && l["raw_label"].is_string())
            b.raw_label = trimmed(l["raw_label"].get<std::string>());
          b.start_t = l["start_t"].get<double>();
          b.end_t = l["end_t"].get<double>();
        }
        if (!ok || b.proc_label.empty() || !std::isfinite(b.start_t) || !std::isfinite(b.end_t) ||
            b.end_t <= b.start_t || b.start_t < 0 || b.end_t > 1e6) {
          skip("sequence " + s.id + ": label " + std::to_string(k) + " is malformed");
          continue;
        }
        s.labels.push_back(std::move(b));
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

BabelPlan plan_babel_sequence(const std::vector<BabelLabel>& labels, double fps, int n_frames, int min_len,
                              int max_len) {
  // Segments in frames, sorted by start; poses dropped (steps 1, 2).
  std::vector<Interval> segs;
  for (size_t k = 0; k < labels.size(); ++k) {
    const BabelLabel& l = labels[k];
    if (is_pose_label(l.proc_label)) continue;
    Interval iv;
    // Times are decimal seconds: 1.9 s * 30 fps is frame 57, though 1.9 * 30 < 57 in binary.
    iv.first = std::max(0, int(std::floor(std::min(l.start_t * fps, 1e9) + 1e-6)));
    iv.end = std::min(n_frames, int(std::floor(std::min(l.end_t * fps, 1e9) + 1e-6)));
    if (iv.end <= iv.first) continue;
    iv.transition = is_transition_label(l.proc_label);
    iv.texts.push_back(normalise_label(l.proc_label));
    const std::string raw = normalise_label(l.raw_label);
    if (!raw.empty() && raw != iv.texts[0]) iv.texts.push_back(raw);
    iv.order = int(k);
    segs.push_back(std::move(iv));
  }
  std::sort(segs.begin(), segs.end(), [](const Interval& a, const Interval& b) {
    return std::tie(a.first, a.end, a.order) < std::tie(b.first, b.end, b.order);
  });

  BabelPlan plan;
  for (const Interval& s : segs)
    if (!s.transition && s.end - s.first >= min_len) plan.segments.push_back(span(s.first, s.end, s.texts));

  // Candidates are kept or dropped as they are made (step 6), never collected: with many
  // overlapping labels there are O(labels^3) of them, and most do not fit.
  std::set<std::tuple<int, int, int>> seen;
  auto fits = [&](int n) { return n >= min_len && n <= max_len; };
  auto keep = [&](const BabelCut& c, const Interval& a, const Interval& b) {
    if (fits(c.cut - c.first) && fits(c.end - c.cut) && seen.insert({c.first, c.cut - c.first, c.end - c.cut}).second)
      plan.pairs.push_back({span(c.first, c.cut, a.texts), span(c.cut, c.end, b.texts), c.through_transition});
  };
  for (const Interval& a : segs) {
    if (a.transition) continue;
    for (const Interval& b : segs)
      if (!b.transition && follows(a, b)) keep(split_at_midpoint(a, b), a, b);  // step 3
    for (const Interval& t : segs) {
      if (!t.transition || !follows(a, t)) continue;
      for (const Interval& b : segs)
        if (!b.transition && follows(t, b)) keep(through_transition(a, t, b), a, b);  // step 4
    }
  }
  return plan;
}

}  // namespace pcmdm
