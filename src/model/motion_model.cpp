#include "model/motion_model.h"

#include <filesystem>

#include "io/safetensors.h"
#include "io/safetensors_checksum.h"
#include "motion/heading_names.h"
#include "text/builtin_text_encoder.h"
#include "text/safetensors_torch.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"

namespace pcmdm {
namespace {

nlohmann::json skeleton_to_json(const Skeleton& s) {
  nlohmann::json j;
  j["names"] = s.names;
  j["parents"] = s.parents;
  nlohmann::json offsets = nlohmann::json::array(), ends = nlohmann::json::array();
  for (size_t i = 0; i < s.offsets.size(); ++i) {
    offsets.push_back({s.offsets[i][0], s.offsets[i][1], s.offsets[i][2]});
    if (i < s.has_end_site.size() && s.has_end_site[i])
      ends.push_back({s.end_sites[i][0], s.end_sites[i][1], s.end_sites[i][2]});
    else
      ends.push_back(nullptr);
  }
  j["offsets"] = offsets;
  j["end_sites"] = ends;
  j["up_axis"] = s.up_axis;
  j["metres_per_unit"] = s.metres_per_unit;
  return j;
}

Skeleton skeleton_from_json(const nlohmann::json& j, const std::string& where) {
  Skeleton s;
  try {
    s.names = j.at("names").get<std::vector<std::string>>();
    s.parents = j.at("parents").get<std::vector<int>>();
    for (const auto& o : j.at("offsets")) s.offsets.push_back({o.at(0), o.at(1), o.at(2)});
    for (const auto& e : j.at("end_sites")) {
      s.has_end_site.push_back(!e.is_null());
      s.end_sites.push_back(e.is_null() ? Vec3{0, 0, 0} : Vec3{e.at(0), e.at(1), e.at(2)});
    }
    s.up_axis = j.at("up_axis");
    s.metres_per_unit = j.at("metres_per_unit");
  } catch (const nlohmann::json::exception& e) {
    fail_input(where, std::string("bad skeleton: ") + e.what());
  }
  s.validate(where);
  return s;
}

std::string resolve_dir(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  check_input(fs::exists(path, ec), path, "no such model folder or file");
  if (fs::is_directory(path, ec)) return path;
  return fs::path(path).parent_path().string();
}

}  // namespace

torch::Tensor MotionModel::normalize(const torch::Tensor& f) const {
  auto m = torch::tensor(mean).to(f.device()), s = torch::tensor(std).to(f.device());
  return (f - m.to(f.dtype())) / s.to(f.dtype());
}

torch::Tensor MotionModel::unnormalize(const torch::Tensor& f) const {
  auto m = torch::tensor(mean).to(f.device()), s = torch::tensor(std).to(f.device());
  return f * s.to(f.dtype()) + m.to(f.dtype());
}

torch::Device MotionModel::device() const { return denoiser->parameters().front().device(); }

void MotionModel::save(const std::string& dir) const {
  make_directories(dir);
  auto* builtin = dynamic_cast<BuiltinTextEncoderImpl*>(text_module.get());
  check_input(builtin != nullptr, dir, "only models with the built-in text encoder can be saved");
  SafeTensorsFile weights = module_state(*denoiser, "denoiser.");
  for (auto& [name, t] : module_state(*text_module, "text.").tensors) weights.tensors[name] = t;
  weights.tensors["normalization.mean"] = SafeTensor::from_float(mean, {int64_t(mean.size())});
  weights.tensors["normalization.std"] = SafeTensor::from_float(std, {int64_t(std.size())});
  weights.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(weights));
  weights.metadata["format"] = "pcmdm-model-1";

  nlohmann::json j;
  j["format"] = "pcmdm-model-1";
  j["denoiser"] = config.to_json();
  j["text_encoder"] = {{"kind", "builtin"}, {"builtin", builtin->to_json()}};
  j["skeleton"] = skeleton_to_json(skeleton);
  j["fps"] = fps;
  j["features"] = {{"heading", heading_name(feature_options.heading)},
                   {"add_quarter_turn", feature_options.add_quarter_turn}};
  j["min_frames"] = min_frames;
  j["max_frames"] = max_frames;
  j["provenance"] = provenance;
  write_safetensors(dir + "/model.safetensors", weights);
  write_file_atomic(dir + "/model.json", j.dump(2) + "\n");
}

MotionModel MotionModel::load(const std::string& path, torch::Device device) {
  const std::string dir = resolve_dir(path);
  const std::string json_path = dir + "/model.json";
  const std::string weights_path = dir + "/model.safetensors";
  nlohmann::json j = read_json_file(json_path);
  MotionModel m;
  try {
    check_input(j.value("format", "") == "pcmdm-model-1", json_path, "not a pcmdm model (format)");
    m.config = DenoiserConfig::from_json(j.at("denoiser"));
    m.skeleton = skeleton_from_json(j.at("skeleton"), json_path);
    m.fps = j.at("fps");
    m.feature_options.heading = heading_from_name(j.at("features").at("heading"), json_path);
    m.feature_options.add_quarter_turn = j.at("features").at("add_quarter_turn");
    m.min_frames = j.at("min_frames");
    m.max_frames = j.at("max_frames");
    m.provenance = j.value("provenance", nlohmann::json::object());
    check_input(j.at("text_encoder").at("kind") == "builtin", json_path, "unknown text encoder kind");
    auto text = builtin_text_encoder_from_json(j.at("text_encoder").at("builtin"), json_path);
    m.text_module = text.ptr();
    m.text_encoder = text.ptr();
  } catch (const nlohmann::json::exception& e) {
    fail_input(json_path, std::string("bad model description: ") + e.what());
  }
  check_input(m.fps > 0 && m.fps <= 1000, json_path, "fps out of range");
  check_input(feature_dim(m.skeleton.n_joints()) == m.config.feature_dim, json_path,
              "feature size does not match the skeleton's joint count");

  SafeTensorsFile weights = read_safetensors(weights_path);
  auto crc = weights.metadata.find("pcmdm.crc32");
  check_input(crc != weights.metadata.end() && crc->second == std::to_string(safetensors_checksum(weights)),
              weights_path, "checksum mismatch: the file is corrupted");
  m.denoiser = Denoiser(m.config);
  load_module_state(*m.denoiser, weights, weights_path, "denoiser.");
  load_module_state(*m.text_module, weights, weights_path, "text.");
  m.mean = weights.at("normalization.mean", weights_path).as_float();
  m.std = weights.at("normalization.std", weights_path).as_float();
  check_input(int(m.mean.size()) == m.config.feature_dim && m.std.size() == m.mean.size(), weights_path,
              "normalisation statistics have the wrong size");
  m.denoiser->to(device);
  m.text_module->to(device);
  m.denoiser->eval();
  m.text_module->eval();
  return m;
}

}  // namespace pcmdm
