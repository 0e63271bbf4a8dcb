// `pcmdm prepare --dataset babel --root DIR`: DIR holds train.json / val.json and the AMASS .npz
// files their feat_p entries name (relative to DIR).
#include <filesystem>

#include "data/babel.h"
#include "data/prepare.h"
#include "data/windows.h"
#include "io/amass.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace fs = std::filesystem;

namespace {

// feat_p as given, else with leading folders dropped one by one (BABEL writes "CMU/CMU/86/..."
// where an unpacked AMASS copy may have "CMU/86/...").
std::string resolve_feat_p(const fs::path& root, const std::string& feat_p) {
  fs::path rel(feat_p);
  std::error_code ec;
  while (!rel.empty()) {
    if (rel.is_absolute()) rel = rel.relative_path();
    const fs::path candidate = root / rel;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    auto it = rel.begin();
    if (++it == rel.end()) break;
    fs::path rest;
    for (; it != rel.end(); ++it) rest /= *it;
    rel = rest;
  }
  return "";
}

void add_warning(Dataset& ds, const std::string& w, int& dropped) {
  if (ds.warnings.size() < 1000)
    ds.warnings.push_back(w);
  else
    ++dropped;
}

}  // namespace

Dataset prepare_babel(const std::string& root, const PrepareOptions& opt) {
  std::error_code ec;
  check_input(fs::is_directory(root, ec), root, "not a directory");
  Dataset ds = empty_dataset("babel", opt, FeatureOptions::smpl_reference(), Split::Val);  // BABEL's public split
  ds.skeleton = Skeleton::smpl_neutral();
  ds.dim = feature_dim(ds.skeleton.n_joints());

  struct Entry {
    BabelSequence seq;
    Split split;
  };
  std::vector<Entry> entries;
  int dropped = 0, without_frame_labels = 0;
  for (auto [file, split] : {std::pair{"train.json", Split::Train}, std::pair{"val.json", Split::Val}}) {
    const fs::path p = fs::path(root) / file;
    if (!fs::exists(p, ec)) continue;
    BabelParseReport report;
    for (BabelSequence& s : parse_babel_json(read_file(p.string()), p.string(), &report)) {
      if (s.has_frame_labels)
        entries.push_back({std::move(s), split});
      else
        ++without_frame_labels;
    }
    for (const std::string& w : report.skipped) add_warning(ds, "skipped: " + w, dropped);
  }
  check_input(!entries.empty(), root,
              "no BABEL sequences with frame labels (expected train.json and/or val.json with frame_ann)");
  if (without_frame_labels > 0)
    ds.warnings.push_back(std::to_string(without_frame_labels) + " sequences without frame_ann skipped");

  const std::vector<size_t> chosen = spread_subset(entries.size(), opt.limit);
  for (size_t k = 0; k < chosen.size(); ++k) {
    const Entry& e = entries[chosen[k]];
    const std::string where = "sequence " + e.seq.id;
    const std::string path = resolve_feat_p(root, e.seq.feat_p);
    try {
      check_input(!path.empty(), where, "AMASS file " + e.seq.feat_p + " not found under " + root);
      const AmassMotion amass = read_amass(path, ds.fps);
      const Motion& m = amass.motion;
      const BabelPlan plan = plan_babel_sequence(e.seq.labels, ds.fps, m.n_frames, ds.min_len, ds.max_len);
      ds.sources.push_back({e.seq.id, e.split, m.n_frames});
      for (const BabelSpan& s : plan.segments)
        for (const Window& w : clip_windows(s.n_frames, ds.min_len, ds.max_len))
          ds.clips.push_back(make_sample(ds.skeleton, m, s.first + w.first, {{w.n_frames, s.texts}}, ds.feature_options,
                                         e.seq.id, e.split));
      for (const BabelPair& p : plan.pairs)
        ds.pairs.push_back(make_sample(ds.skeleton, m, p.a.first,
                                       {{p.a.n_frames, p.a.texts}, {p.b.n_frames, p.b.texts}}, ds.feature_options,
                                       e.seq.id, e.split));
    } catch (const Error& err) {
      if (err.kind() != ErrorKind::BadInput) throw;
      add_warning(ds, std::string("skipped: ") + err.what(), dropped);
    }
    if (opt.progress) opt.progress(int64_t(k + 1), int64_t(chosen.size()));
  }
  if (dropped > 0) ds.warnings.push_back("... and " + std::to_string(dropped) + " more warnings");
  check_input(!ds.sources.empty(), root, "no BABEL sequence could be loaded (see the AMASS paths in feat_p)");
  check_input(!ds.clips.empty() || !ds.pairs.empty(), root,
              "no segment of " + std::to_string(ds.min_len) + ".." + std::to_string(ds.max_len) + " frames");
  compute_normalisation(ds);
  return ds;
}

}  // namespace pcmdm
