#include "data/dataset.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "util/error.h"

namespace pcmdm {

const char* split_name(Split s) {
  switch (s) {
    case Split::Train:
      return "train";
    case Split::Val:
      return "val";
    case Split::Test:
      return "test";
  }
  return "?";
}

Split parse_split(const std::string& name, const std::string& where) {
  if (name == "train") return Split::Train;
  if (name == "val") return Split::Val;
  if (name == "test") return Split::Test;
  fail_input(where, "unknown split '" + name + "' (expected train, val or test)");
}

int Sample::n_frames() const {
  int n = 0;
  for (const Segment& s : segments) n += s.n_frames;
  return n;
}

void Dataset::normalise(float* rows, int n_frames) const { normalise(rows, n_frames, std); }

void Dataset::normalise(float* rows, int n_frames, const std::vector<float>& with_std) const {
  for (int t = 0; t < n_frames; ++t)
    for (int d = 0; d < dim; ++d) rows[size_t(t) * dim + d] = (rows[size_t(t) * dim + d] - mean[d]) / with_std[d];
}

void Dataset::denormalise(float* rows, int n_frames) const {
  for (int t = 0; t < n_frames; ++t)
    for (int d = 0; d < dim; ++d) rows[size_t(t) * dim + d] = rows[size_t(t) * dim + d] * std[d] + mean[d];
}

void compute_normalisation(Dataset& ds) {
  auto accumulate = [&](const std::vector<Sample>& samples, bool train_only, std::vector<double>& sum,
                        std::vector<double>& sq) {
    int64_t n = 0;
    for (const Sample& s : samples) {
      if (train_only && s.split != Split::Train) continue;
      const int T = s.n_frames();
      for (int t = 0; t < T; ++t)
        for (int d = 0; d < ds.dim; ++d) {
          const double v = s.frame(t, ds.dim)[d];
          sum[d] += v;
          sq[d] += v * v;
        }
      n += T;
    }
    return n;
  };
  std::vector<double> sum(ds.dim, 0.0), sq(ds.dim, 0.0);
  int64_t n = accumulate(ds.clips, true, sum, sq);
  if (n == 0) n = accumulate(ds.pairs, true, sum, sq);
  if (n == 0) {
    n = accumulate(ds.clips, false, sum, sq) + accumulate(ds.pairs, false, sum, sq);
    if (n > 0) ds.warnings.push_back("no train split: normalisation computed over all splits");
  }
  check_input(n > 0, ds.name, "no frames to compute the normalisation from");
  ds.mean.assign(ds.dim, 0.f);
  ds.std.assign(ds.dim, 1.f);
  for (int d = 0; d < ds.dim; ++d) {
    const double mean = sum[d] / n;
    const double sd = std::sqrt(std::max(0.0, sq[d] / n - mean * mean));
    ds.mean[d] = static_cast<float>(mean);
    ds.std[d] = sd < 1e-5 ? 1.f : static_cast<float>(sd);
  }
}

DatasetSummary summarise(const Dataset& ds) {
  DatasetSummary r;
  for (const Source& s : ds.sources)
    for (SplitCounts* c : {&r.per_split[int(s.split)], &r.total}) c->sources.add(s.n_frames);
  for (const Sample& s : ds.clips)
    for (SplitCounts* c : {&r.per_split[int(s.split)], &r.total}) c->clips.add(s.n_frames());
  for (const Sample& s : ds.pairs)
    for (SplitCounts* c : {&r.per_split[int(s.split)], &r.total}) c->pairs.add(s.n_frames());
  r.vocabulary = static_cast<int>(text_vocabulary(ds).size());
  return r;
}

std::string format_summary(const Dataset& ds) {
  const DatasetSummary r = summarise(ds);
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "dataset %s: %d joints, %d features per frame, %.0f fps, segments %d..%d frames\n",
                ds.name.c_str(), ds.skeleton.n_joints(), ds.dim, ds.fps, ds.min_len, ds.max_len);
  out += line;
  std::snprintf(line, sizeof line, "%-6s %8s %10s %7s %8s %10s %7s %10s\n", "split", "sources", "frames", "hours",
                "clips", "clip frm", "pairs", "pair frm");
  out += line;
  auto row = [&](const char* name, const SplitCounts& c) {
    std::snprintf(line, sizeof line, "%-6s %8d %10lld %7.2f %8d %10lld %7d %10lld\n", name, c.sources.count,
                  static_cast<long long>(c.sources.frames), r.hours(c.sources.frames, ds.fps), c.clips.count,
                  static_cast<long long>(c.clips.frames), c.pairs.count, static_cast<long long>(c.pairs.frames));
    out += line;
  };
  for (Split s : {Split::Train, Split::Val, Split::Test}) row(split_name(s), r.per_split[int(s)]);
  row("all", r.total);
  std::snprintf(line, sizeof line, "text vocabulary: %d words; evaluation split: %s; warnings: %zu\n", r.vocabulary,
                split_name(ds.eval_split), ds.warnings.size());
  out += line;
  return out;
}

std::vector<std::string> text_vocabulary(const Dataset& ds) {
  std::set<std::string> words;
  auto scan = [&](const std::string& text) {
    std::string w;
    for (char c : text) {
      const unsigned char u = static_cast<unsigned char>(c);
      if (std::isalnum(u) || c == '\'') {
        w += static_cast<char>(std::tolower(u));
      } else if (!w.empty()) {
        words.insert(w);
        w.clear();
      }
    }
    if (!w.empty()) words.insert(w);
  };
  for (const auto* list : {&ds.clips, &ds.pairs})
    for (const Sample& s : *list)
      for (const Segment& seg : s.segments)
        for (const std::string& t : seg.texts) scan(t);
  return {words.begin(), words.end()};
}

}  // namespace pcmdm
