// The Bandai Namco Research Motion dataset: ds1/ and ds2/, each with cfg/content_label.txt,
// cfg/style_label.txt and data/<stem>.bvh + data/<stem>.json {"content": i, "style": j}.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "data/bandai_text.h"
#include "data/prepare.h"
#include "data/windows.h"
#include "io/bvh.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> read_label_file(const std::string& path) {
  std::vector<std::string> labels;
  std::string line;
  for (char c : read_file(path) + "\n") {
    if (c != '\n') {
      line += c;
      continue;
    }
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.erase(line.begin());
    if (!line.empty()) labels.push_back(line);
    line.clear();
  }
  check_input(!labels.empty(), path, "no labels");
  return labels;
}

bool is_part(const fs::path& dir) { return fs::is_directory(dir / "cfg") && fs::is_directory(dir / "data"); }

// The dataset parts under root: root itself if it is one (has cfg/ and data/), else its subfolders.
std::vector<fs::path> find_parts(const std::string& root) {
  std::error_code ec;
  check_input(fs::is_directory(root, ec), root, "not a directory");
  if (is_part(root)) return {fs::path(root)};
  std::vector<fs::path> parts;
  for (const auto& e : fs::directory_iterator(root, ec))
    if (e.is_directory() && is_part(e.path())) parts.push_back(e.path());
  std::sort(parts.begin(), parts.end());
  check_input(!parts.empty(), root, "no Bandai dataset here (expected ds1/ and ds2/, each with cfg/ and data/)");
  return parts;
}

struct BandaiClip {
  std::string stem;
  fs::path bvh;
  std::string content, style;  // labels, e.g. "dataset-2_wave-left-hand", "dataset-2_elderly"
};

// Reads <stem>.json; on any problem, returns false with the reason.
bool read_clip_labels(const fs::path& json_path, const std::vector<std::string>& contents,
                      const std::vector<std::string>& styles, BandaiClip& clip, std::string& why) {
  std::error_code ec;
  if (!fs::exists(json_path, ec)) {
    why = "missing " + json_path.filename().string();
    return false;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(json_path.string()));
    const auto& c = j.at("content");
    const auto& s = j.at("style");
    if (!c.is_number_integer() || !s.is_number_integer()) throw std::runtime_error("content/style must be integers");
    const int64_t ci = c.get<int64_t>(), si = s.get<int64_t>();
    if (ci < 0 || size_t(ci) >= contents.size())
      throw std::runtime_error("content " + std::to_string(ci) + " has no label");
    if (si < 0 || size_t(si) >= styles.size())
      throw std::runtime_error("style " + std::to_string(si) + " has no label");
    clip.content = contents[size_t(ci)];
    clip.style = styles[size_t(si)];
    return true;
  } catch (const std::exception& e) {
    why = json_path.filename().string() + ": " + e.what();
    return false;
  }
}

}  // namespace

Dataset prepare_bandai(const std::string& root, const PrepareOptions& opt) {
  Dataset ds = empty_dataset("bandai", opt, FeatureOptions{HeadingMode::Robust, false}, Split::Test);

  // Pass 1: labels of every clip (cheap), so the split does not depend on `limit`.
  std::vector<BandaiClip> clips;
  for (const fs::path& part : find_parts(root)) {
    const auto contents = read_label_file((part / "cfg" / "content_label.txt").string());
    const auto styles = read_label_file((part / "cfg" / "style_label.txt").string());
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(part / "data"))
      if (e.is_regular_file() && e.path().extension() == ".bvh") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      BandaiClip c{f.stem().string(), f, "", ""};
      std::string why;
      if (read_clip_labels(fs::path(f).replace_extension(".json"), contents, styles, c, why))
        clips.push_back(c);
      else
        ds.warnings.push_back(c.stem + ": skipped: " + why);
    }
  }
  check_input(!clips.empty(), root, "no usable Bandai clips (.bvh with .json labels)");
  std::vector<SplitItem> items;
  for (const BandaiClip& c : clips) items.push_back({c.stem, c.content + "|" + c.style, c.content});
  const std::vector<Split> splits = assign_splits(items);

  // Pass 2: motion.
  const std::vector<size_t> chosen = spread_subset(clips.size(), opt.limit);
  bool have_skeleton = false;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const BandaiClip& c = clips[chosen[k]];
    try {
      BvhReadOptions bvh_opt;
      bvh_opt.collapse_moving_root = true;  // joint_Root carries the travel in a few ds1 clips
      BvhClip bvh = read_bvh(c.bvh.string(), bvh_opt);
      if (!have_skeleton) {
        ds.skeleton = bvh.skeleton;
        ds.dim = feature_dim(ds.skeleton.n_joints());
        have_skeleton = true;
      } else if (bvh.skeleton.names != ds.skeleton.names || bvh.skeleton.parents != ds.skeleton.parents) {
        throw Error(ErrorKind::BadInput, c.stem + ": skeleton differs from " + clips[chosen[0]].stem + "'s");
      }
      const Motion motion = std::abs(bvh.motion.fps - ds.fps) > 1e-6 ? resample(bvh.motion, ds.fps) : bvh.motion;
      add_single_action_source(ds, motion, c.stem, splits[chosen[k]], bandai_texts(c.content, c.style));
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::BadInput) throw;
      ds.warnings.push_back(std::string("skipped: ") + e.what());
    }
    if (opt.progress) opt.progress(int64_t(k + 1), int64_t(chosen.size()));
  }
  check_input(have_skeleton && !ds.sources.empty(), root, "no Bandai clip could be read");
  compute_normalisation(ds);
  return ds;
}

}  // namespace pcmdm
