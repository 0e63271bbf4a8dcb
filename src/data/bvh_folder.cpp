// `pcmdm prepare --dataset bvh --root DIR [--labels FILE]`: every .bvh under DIR (recursively),
// texts from FILE ("<stem>\t<text>" lines, one phrasing each) or from <stem>.txt beside the file
// (one phrasing per line; HumanML3D's "text#tokens#from#to" lines keep the text before '#').
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "data/prepare.h"
#include "data/windows.h"
#include "io/bvh.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) lines.push_back(cur);
  return lines;
}

std::map<std::string, std::vector<std::string>> read_label_table(const std::string& path) {
  std::map<std::string, std::vector<std::string>> table;
  const std::vector<std::string> lines = lines_of(read_file(path));
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]);
    if (line.empty() || line[0] == '#') continue;
    const size_t tab = line.find('\t');
    check_input(tab != std::string::npos, path,
                "line " + std::to_string(i + 1) + ": expected \"<file stem><TAB><text>\"");
    const std::string stem = trim(line.substr(0, tab)), text = trim(line.substr(tab + 1));
    check_input(!stem.empty() && !text.empty(), path, "line " + std::to_string(i + 1) + ": empty stem or text");
    auto& texts = table[stem];
    if (std::find(texts.begin(), texts.end(), text) == texts.end()) texts.push_back(text);
  }
  check_input(!table.empty(), path, "no labels");
  return table;
}

std::vector<std::string> read_side_texts(const fs::path& txt) {
  std::vector<std::string> texts;
  for (const std::string& raw : lines_of(read_file(txt.string()))) {
    const std::string text = trim(raw.substr(0, raw.find('#')));
    if (!text.empty() && std::find(texts.begin(), texts.end(), text) == texts.end()) texts.push_back(text);
  }
  return texts;
}

bool is_bvh(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".bvh";
}

}  // namespace

Dataset prepare_bvh_folder(const std::string& root, const PrepareOptions& opt) {
  std::error_code ec;
  check_input(fs::is_directory(root, ec), root, "not a directory");
  Dataset ds = empty_dataset("bvh", opt, FeatureOptions{HeadingMode::Robust, false}, Split::Test);

  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (it->is_regular_file(ec) && is_bvh(it->path())) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  check_input(!files.empty(), root, "no .bvh files");
  std::map<std::string, std::vector<std::string>> table;
  if (!opt.labels.empty()) table = read_label_table(opt.labels);

  struct Item {
    fs::path path;
    std::string name;  // path relative to root, without the extension
    std::vector<std::string> texts;
  };
  std::vector<Item> items;
  std::vector<std::string> unlabelled;
  for (const fs::path& f : files) {
    Item it{f, fs::relative(f, root, ec).replace_extension("").generic_string(), {}};
    if (!opt.labels.empty()) {
      auto found = table.find(it.name);
      if (found == table.end()) found = table.find(f.stem().string());
      if (found != table.end()) it.texts = found->second;
    } else if (fs::path txt = fs::path(f).replace_extension(".txt"); fs::exists(txt, ec)) {
      it.texts = read_side_texts(txt);
    }
    if (it.texts.empty()) {
      unlabelled.push_back(it.name);
      continue;
    }
    items.push_back(std::move(it));
  }
  const std::string why = opt.labels.empty() ? "no <stem>.txt beside it" : "not in " + opt.labels;
  if (unlabelled.size() <= 5) {
    for (const std::string& name : unlabelled) ds.warnings.push_back(name + ": skipped: no text (" + why + ")");
  } else {
    ds.warnings.push_back(std::to_string(unlabelled.size()) + " files skipped without text (" + why + "), e.g. " +
                          unlabelled[0] + ", " + unlabelled[1] + ", " + unlabelled[2]);
  }
  check_input(!items.empty(), root, "no BVH file has a text" + std::string(opt.labels.empty() ? " (<stem>.txt)" : ""));
  std::vector<SplitItem> split_items;
  for (const Item& it : items) split_items.push_back({it.name, "", ""});
  const std::vector<Split> splits = assign_splits(split_items);

  BvhReadOptions bvh_opt;
  bvh_opt.metres_per_unit = opt.bvh_metres_per_unit;
  const std::vector<size_t> chosen = spread_subset(items.size(), opt.limit);
  std::string first_name;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const Item& it = items[chosen[k]];
    BvhClip bvh;
    try {
      bvh = read_bvh(it.path.string(), bvh_opt);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::BadInput) throw;
      ds.warnings.push_back(std::string("skipped: ") + e.what());
      continue;
    }
    if (first_name.empty()) {
      ds.skeleton = bvh.skeleton;
      ds.dim = feature_dim(ds.skeleton.n_joints());
      first_name = it.path.string();
    } else if (bvh.skeleton.names != ds.skeleton.names || bvh.skeleton.parents != ds.skeleton.parents) {
      fail_input(it.path.string(), "its skeleton (" + std::to_string(bvh.skeleton.n_joints()) +
                                       " joints) differs from that of " + first_name + " (" +
                                       std::to_string(ds.skeleton.n_joints()) +
                                       " joints); a dataset needs one skeleton (same joint names and hierarchy)");
    }
    const Motion motion = std::abs(bvh.motion.fps - ds.fps) > 1e-6 ? resample(bvh.motion, ds.fps) : bvh.motion;
    if (motion.n_frames < ds.min_len)
      ds.warnings.push_back(it.name + ": skipped: " + std::to_string(motion.n_frames) + " frames at " +
                            std::to_string(int(ds.fps)) + " fps, fewer than " + std::to_string(ds.min_len));
    else
      add_single_action_source(ds, motion, it.name, splits[chosen[k]], it.texts);
    if (opt.progress) opt.progress(int64_t(k + 1), int64_t(chosen.size()));
  }
  check_input(!ds.sources.empty(), root, "no BVH file could be used");
  compute_normalisation(ds);
  return ds;
}

}  // namespace pcmdm
