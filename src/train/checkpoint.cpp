#include "train/checkpoint.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "text/safetensors_torch.h"
#include "util/error.h"

namespace pcmdm {
namespace {

constexpr const char* kPrefix = "checkpoint-";
constexpr const char* kSuffix = ".safetensors";

// The step in "checkpoint-00001000.safetensors", or -1 for any other name.
int64_t step_of(const std::string& filename) {
  const size_t p = std::strlen(kPrefix), s = std::strlen(kSuffix);
  if (filename.size() <= p + s || filename.compare(0, p, kPrefix) != 0 ||
      filename.compare(filename.size() - s, s, kSuffix) != 0)
    return -1;
  const std::string digits = filename.substr(p, filename.size() - p - s);
  if (digits.empty() || digits.size() > 15 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return -1;
  return std::stoll(digits);
}

SafeTensor scalar_i64(int64_t v) { return SafeTensor::from_int64({v}, {}); }

}  // namespace

std::string checkpoint_path(const std::string& run_dir, int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%08lld%s", kPrefix, static_cast<long long>(step), kSuffix);
  return run_dir + "/" + name;
}

std::vector<std::string> list_checkpoints(const std::string& run_dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<int64_t, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
    const int64_t step = step_of(entry.path().filename().string());
    if (step >= 0 && entry.is_regular_file(ec)) found.emplace_back(step, entry.path().string());
  }
  std::sort(found.begin(), found.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::vector<std::string> paths;
  for (auto& [step, path] : found) paths.push_back(path);
  return paths;
}

SafeTensorsFile make_checkpoint(const torch::nn::Module& denoiser, const torch::nn::Module& text,
                                const AdamW& optimizer, const TrainProgress& progress, const RunConfig& config,
                                const std::vector<float>& mean, const std::vector<float>& std,
                                const torch::nn::Module* ema_denoiser, const torch::nn::Module* ema_text) {
  SafeTensorsFile f = module_state(denoiser, "denoiser.");
  for (auto& [name, t] : module_state(text, "text.").tensors) f.tensors[name] = std::move(t);
  if (ema_denoiser != nullptr && ema_text != nullptr) {
    for (auto& [name, t] : module_state(*ema_denoiser, "ema.denoiser.").tensors) f.tensors[name] = std::move(t);
    for (auto& [name, t] : module_state(*ema_text, "ema.text.").tensors) f.tensors[name] = std::move(t);
  }
  f.tensors["normalization.mean"] = SafeTensor::from_float(mean, {int64_t(mean.size())});
  f.tensors["normalization.std"] = SafeTensor::from_float(std, {int64_t(std.size())});
  for (const auto& [name, s] : optimizer.state()) {
    f.tensors["optim." + name + ".exp_avg"] = from_tensor(s.exp_avg);
    f.tensors["optim." + name + ".exp_avg_sq"] = from_tensor(s.exp_avg_sq);
    f.tensors["optim." + name + ".step"] = scalar_i64(s.step);
  }
  f.tensors["train.step"] = scalar_i64(progress.step);
  std::vector<int64_t> rng;
  for (uint64_t w : progress.rng) rng.push_back(static_cast<int64_t>(w));  // bit pattern kept
  f.tensors["train.rng"] = SafeTensor::from_int64(rng, {4});
  f.tensors["train.seconds"] = SafeTensor::from_double({progress.seconds}, {});
  f.metadata["format"] = kCheckpointFormat;
  f.metadata["pcmdm.config"] = config.to_json().dump();
  f.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(f));
  return f;
}

void write_checkpoint(const std::string& run_dir, const SafeTensorsFile& checkpoint, int64_t step, int keep) {
  write_safetensors(checkpoint_path(run_dir, step), checkpoint);
  const std::vector<std::string> all = list_checkpoints(run_dir);
  for (size_t i = size_t(std::max(keep, 1)); i < all.size(); ++i) std::remove(all[i].c_str());
}

SafeTensorsFile read_checkpoint(const std::string& path) {
  SafeTensorsFile f;
  try {
    f = read_safetensors(path);
  } catch (const Error& e) {  // a truncated or damaged file fails to parse
    fail_input(path, std::string("unreadable checkpoint (truncated or corrupted): ") + e.what());
  }
  verify_checkpoint(f, path);
  return f;
}

RunConfig checkpoint_config(const SafeTensorsFile& checkpoint, const std::string& where) {
  auto it = checkpoint.metadata.find("pcmdm.config");
  check_input(it != checkpoint.metadata.end(), where, "the checkpoint holds no run config");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(it->second);
  } catch (const nlohmann::json::exception& e) {
    fail_input(where, std::string("the checkpoint's run config is not valid JSON: ") + e.what());
  }
  return RunConfig::from_json(j, where);
}

namespace {
const std::vector<std::string> kBranchAdds = {"time_film.", "learned_filter.", "learned_filter_time.",
                                              "correction_net."};
}  // namespace

bool is_branch_add(const std::string& denoiser_parameter) {
  for (const std::string& prefix : kBranchAdds)
    if (denoiser_parameter.rfind(prefix, 0) == 0) return true;
  return false;
}

void restore_checkpoint(const SafeTensorsFile& checkpoint, const std::string& where, torch::nn::Module& denoiser,
                        torch::nn::Module& text, AdamW& optimizer, TrainProgress& progress) {
  load_module_state(denoiser, checkpoint, where, "denoiser.", true, kBranchAdds);
  load_module_state(text, checkpoint, where, "text.");
  optimizer.state().clear();
  for (const auto& [name, p] : optimizer.params()) {
    const std::string key = "optim." + name;
    if (!checkpoint.has(key + ".step")) continue;  // never had a gradient
    AdamWParamState s;
    s.step = checkpoint.at(key + ".step", where).as_int64().at(0);
    s.exp_avg = to_tensor(checkpoint.at(key + ".exp_avg", where), where).to(p.device(), p.scalar_type());
    s.exp_avg_sq = to_tensor(checkpoint.at(key + ".exp_avg_sq", where), where).to(p.device(), p.scalar_type());
    check_input(s.step >= 1 && s.exp_avg.sizes() == p.sizes() && s.exp_avg_sq.sizes() == p.sizes(), where,
                "optimiser state of '" + name + "' does not fit the parameter");
    optimizer.state()[name] = std::move(s);
  }
  progress.step = checkpoint.at("train.step", where).as_int64().at(0);
  const std::vector<int64_t> rng = checkpoint.at("train.rng", where).as_int64();
  check_input(rng.size() == 4, where, "train.rng must hold 4 words");
  for (size_t i = 0; i < 4; ++i) progress.rng[i] = static_cast<uint64_t>(rng[i]);
  progress.seconds = checkpoint.at("train.seconds", where).as_double().at(0);
  check_input(progress.step >= 0, where, "negative step count");
}

bool restore_ema(const SafeTensorsFile& checkpoint, const std::string& where, torch::nn::Module& ema_denoiser,
                 torch::nn::Module& ema_text) {
  bool any = false;
  for (const auto& [name, t] : checkpoint.tensors) any = any || name.rfind("ema.", 0) == 0;
  if (!any) return false;
  load_module_state(ema_denoiser, checkpoint, where, "ema.denoiser.", true, kBranchAdds);
  load_module_state(ema_text, checkpoint, where, "ema.text.");
  return true;
}

}  // namespace pcmdm
