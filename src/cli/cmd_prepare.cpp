// pcmdm prepare: raw data (Bandai BVH, BABEL + AMASS, a BVH folder) -> one .pcd dataset file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "data/dataset_file.h"
#include "data/prepare.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace pcmdm::cli {
namespace {

struct PrepareArgs {
  std::string dataset, out;
  std::vector<std::string> roots;
  PrepareOptions options;
  bool quiet = false;
};

void run_prepare(PrepareArgs& a) {
  check_input(a.out.size() > 4 && a.out.substr(a.out.size() - 4) == ".pcd", "--out",
              "the output must be a .pcd file, got '" + a.out + "'");
  // Fail on an unwritable destination now, not after minutes of work.
  const std::string parent = std::filesystem::path(a.out).parent_path().string();
  if (!parent.empty()) make_directories(parent);
  install_interrupt_handler();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Dataset> parts;
  for (size_t k = 0; k < a.roots.size(); ++k) {
    std::unique_ptr<Progress> progress;
    const std::string label =
        "prepare " + a.dataset +
        (a.roots.size() > 1 ? " (root " + std::to_string(k + 1) + "/" + std::to_string(a.roots.size()) + ")" : "");
    a.options.progress = [&](int64_t done, int64_t total) {
      if (interrupted()) fail_input("prepare", "interrupted; nothing was written");
      if (!progress) progress = std::make_unique<Progress>(label, total, !a.quiet);
      progress->update(done);
    };
    parts.push_back(prepare_dataset(a.dataset, a.roots[k], a.options));
    if (progress) progress->finish();
  }
  const Dataset ds = merge_datasets(std::move(parts), a.roots);
  save_dataset(a.out, ds);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.quiet) return;
  const size_t shown = std::min<size_t>(ds.warnings.size(), 20);
  for (size_t i = 0; i < shown; ++i) std::fprintf(stderr, "warning: %s\n", ds.warnings[i].c_str());
  if (ds.warnings.size() > shown)
    std::fprintf(stderr, "warning: ... and %zu more (all are listed in the .pcd metadata)\n",
                 ds.warnings.size() - shown);
  std::printf("%s", format_summary(ds).c_str());
  std::printf("wrote %s in %.1f s\n", a.out.c_str(), seconds);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<PrepareArgs>();
  auto* sub = app.add_subcommand("prepare", "Turn raw motion data into one dataset file (.pcd) for training");
  sub->add_option("--dataset", a->dataset, "bandai | babel | bvh")
      ->required()
      ->check(CLI::IsMember({"bandai", "babel", "bvh"}));
  sub->add_option("--root", a->roots,
                  "bandai: the folder holding ds1/ and ds2/ (or one part with cfg/ and data/); babel: the folder "
                  "with train.json, val.json and the AMASS files; bvh: a folder of .bvh files. Repeat it to join "
                  "several roots into one data set (each keeps its own split)")
      ->required()
      ->take_all();
  sub->add_option("--labels", a->options.labels,
                  "bvh: a TSV of \"<file stem>\\t<text>\" lines (default: <stem>.txt beside each file)");
  sub->add_option("--max-len", a->options.max_len, "Longest segment, in frames")->capture_default_str();
  sub->add_option("--min-len", a->options.min_len, "Shortest segment, in frames")->capture_default_str();
  sub->add_option("--fps", a->options.fps, "Frame rate everything is resampled to")->capture_default_str();
  sub->add_option("--bvh-unit", a->options.bvh_metres_per_unit, "bvh: metres per BVH unit (0.01 = centimetres)")
      ->capture_default_str();
  sub->add_option("--limit", a->options.limit, "Only about N source files, spread evenly (0 = all)")
      ->capture_default_str();
  sub->add_option("--out", a->out, "The dataset file to write (.pcd)")->required();
  sub->add_flag("--quiet", a->quiet, "No progress or summary");
  sub->callback([a] { run_prepare(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 10);
}  // namespace pcmdm::cli
