// DenoiserConfig <-> JSON, with the checks that keep nonsense sizes out of the network.
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/denoiser.h"
#include "util/error.h"

namespace pcmdm {

namespace {

int read_int(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_number_integer(), where, "\"" + key + "\" must be an integer, got " + v.dump());
  const int64_t n = v.get<int64_t>();
  check_input(n >= -1000000000 && n <= 1000000000, where, "\"" + key + "\" is out of range");
  return static_cast<int>(n);
}

double read_double(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_number(), where, "\"" + key + "\" must be a number, got " + v.dump());
  return v.get<double>();
}

void check_range(int v, int lo, int hi, const std::string& where, const std::string& key) {
  check_input(v >= lo && v <= hi, where,
              key + " = " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
}

}  // namespace

nlohmann::json DenoiserConfig::to_json() const {
  nlohmann::json j = {{"feature_dim", feature_dim}, {"latent_dim", latent_dim}, {"num_heads", num_heads},
                      {"ff_dim", ff_dim},           {"num_layers", num_layers}, {"dropout", dropout},
                      {"past_frames", past_frames}, {"text_dim", text_dim},     {"max_frames", max_frames}};
  if (input_skip) j["input_skip"] = true;  // absent = the paper's x0 network, as in older files
  if (skip_data_std > 0) j["skip_data_std"] = skip_data_std;
  if (skip_smooth_frames > 0) j["skip_smooth_frames"] = skip_smooth_frames;
  if (skip_root_data_std > 0) j["skip_root_data_std"] = skip_root_data_std;
  if (time_film) j["time_film"] = true;
  if (pre_ln) j["pre_ln"] = true;
  if (learned_filter_taps > 0) j["learned_filter_taps"] = learned_filter_taps;
  if (learned_filter_data_std > 0) j["learned_filter_data_std"] = learned_filter_data_std;
  if (learned_filter_time_basis) j["learned_filter_time_basis"] = true;
  if (correction_net_width > 0) {
    j["correction_net_width"] = correction_net_width;
    j["correction_net_frames"] = correction_net_frames;
    j["correction_net_data_std"] = correction_net_data_std;
    if (correction_net_max_t > 0) j["correction_net_max_t"] = correction_net_max_t;
  }
  return j;
}

DenoiserConfig DenoiserConfig::from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object(), where, "expected a JSON object");
  DenoiserConfig c;
  for (const auto& [key, v] : j.items()) {
    if (!key.empty() && key[0] == '_') continue;  // a comment
    if (key == "feature_dim")
      c.feature_dim = read_int(v, where, key);
    else if (key == "latent_dim")
      c.latent_dim = read_int(v, where, key);
    else if (key == "num_heads")
      c.num_heads = read_int(v, where, key);
    else if (key == "ff_dim")
      c.ff_dim = read_int(v, where, key);
    else if (key == "num_layers")
      c.num_layers = read_int(v, where, key);
    else if (key == "dropout")
      c.dropout = read_double(v, where, key);
    else if (key == "past_frames")
      c.past_frames = read_int(v, where, key);
    else if (key == "text_dim")
      c.text_dim = read_int(v, where, key);
    else if (key == "max_frames")
      c.max_frames = read_int(v, where, key);
    else if (key == "input_skip") {
      check_input(v.is_boolean(), where, "\"input_skip\" must be true or false, got " + v.dump());
      c.input_skip = v.get<bool>();
    } else if (key == "skip_data_std")
      c.skip_data_std = read_double(v, where, key);
    else if (key == "skip_smooth_frames")
      c.skip_smooth_frames = read_double(v, where, key);
    else if (key == "skip_root_data_std")
      c.skip_root_data_std = read_double(v, where, key);
    else if (key == "time_film") {
      check_input(v.is_boolean(), where, "\"time_film\" must be true or false, got " + v.dump());
      c.time_film = v.get<bool>();
    } else if (key == "pre_ln") {
      check_input(v.is_boolean(), where, "\"pre_ln\" must be true or false, got " + v.dump());
      c.pre_ln = v.get<bool>();
    } else if (key == "learned_filter_taps")
      c.learned_filter_taps = read_int(v, where, key);
    else if (key == "learned_filter_data_std")
      c.learned_filter_data_std = read_double(v, where, key);
    else if (key == "correction_net_width")
      c.correction_net_width = read_int(v, where, key);
    else if (key == "correction_net_frames")
      c.correction_net_frames = read_int(v, where, key);
    else if (key == "correction_net_data_std")
      c.correction_net_data_std = read_double(v, where, key);
    else if (key == "correction_net_max_t")
      c.correction_net_max_t = read_int(v, where, key);
    else if (key == "learned_filter_time_basis") {
      check_input(v.is_boolean(), where, "\"learned_filter_time_basis\" must be true or false, got " + v.dump());
      c.learned_filter_time_basis = v.get<bool>();
    } else
      fail_input(where, "unknown key \"" + key + "\"");
  }
  for (const char* key : {"correction_net_frames", "correction_net_data_std", "correction_net_max_t"})
    check_input(!j.contains(key) || c.correction_net_width > 0, where,
                std::string(key) + " shapes the correction net: it needs correction_net_width > 0");
  c.validate(where);
  return c;
}

DenoiserConfig DenoiserConfig::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  check_input(bool(in), path, "cannot open the denoiser config");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {  // also out_of_range: "1e999"
    fail_input(path, std::string("not valid JSON: ") + e.what());
  }
  return from_json(j, path);
}

void DenoiserConfig::validate(const std::string& where) const {
  check_range(feature_dim, 1, 1 << 16, where, "feature_dim");
  check_range(latent_dim, 2, 1 << 15, where, "latent_dim");
  check_input(latent_dim % 2 == 0, where, "latent_dim must be even (sinusoidal positions)");
  check_range(num_heads, 1, latent_dim, where, "num_heads");
  check_input(
      latent_dim % num_heads == 0, where,
      "num_heads = " + std::to_string(num_heads) + " does not divide latent_dim = " + std::to_string(latent_dim));
  check_range(ff_dim, 1, 1 << 17, where, "ff_dim");
  check_range(num_layers, 1, 256, where, "num_layers");
  check_input(dropout >= 0.0 && dropout < 1.0, where, "dropout = " + std::to_string(dropout) + " is outside [0, 1)");
  check_range(past_frames, 0, 1024, where, "past_frames");
  check_range(text_dim, 1, 1 << 16, where, "text_dim");
  check_range(max_frames, 1, 1 << 16, where, "max_frames");
  check_input(std::isfinite(skip_data_std) && skip_data_std >= 0.0 && skip_data_std <= 10.0, where,
              "skip_data_std = " + std::to_string(skip_data_std) + " is outside [0, 10] (0 = off)");
  check_input(!(input_skip && skip_data_std > 0), where, "input_skip and skip_data_std are two skips: choose one");
  check_input(std::isfinite(skip_smooth_frames) && skip_smooth_frames >= 0.0 && skip_smooth_frames <= 30.0, where,
              "skip_smooth_frames = " + std::to_string(skip_smooth_frames) + " is outside [0, 30] (0 = off)");
  check_input(skip_smooth_frames == 0.0 || skip_data_std > 0, where,
              "skip_smooth_frames smooths the Wiener blend: it needs skip_data_std > 0");
  check_input(std::isfinite(skip_root_data_std) && skip_root_data_std >= 0.0 && skip_root_data_std <= 10.0, where,
              "skip_root_data_std = " + std::to_string(skip_root_data_std) + " is outside [0, 10] (0 = off)");
  check_input(skip_root_data_std == 0.0 || (skip_data_std > 0 && feature_dim > 3), where,
              "skip_root_data_std is the Wiener blend's sd for the root features: it needs skip_data_std > 0");
  check_range(learned_filter_taps, 0, 31, where, "learned_filter_taps");
  check_input(
      learned_filter_taps == 0 || learned_filter_taps % 2 == 1, where,
      "learned_filter_taps must be odd (a filter centred on its frame), got " + std::to_string(learned_filter_taps));
  check_input(learned_filter_taps == 0 || !any_skip(), where,
              "learned_filter_taps and the input skips both mix x_t into the output: choose one");
  check_input(
      std::isfinite(learned_filter_data_std) && learned_filter_data_std >= 0.0 && learned_filter_data_std <= 10.0,
      where, "learned_filter_data_std = " + std::to_string(learned_filter_data_std) + " is outside [0, 10] (0 = off)");
  check_input(learned_filter_data_std == 0.0 || learned_filter_taps > 0, where,
              "learned_filter_data_std gates the learned filter: it needs learned_filter_taps > 0");
  check_input(!learned_filter_time_basis || learned_filter_taps > 0, where,
              "learned_filter_time_basis feeds the learned filter: it needs learned_filter_taps > 0");
  check_range(correction_net_width, 0, 1024, where, "correction_net_width");
  check_range(correction_net_frames, 1, 15, where, "correction_net_frames");
  check_range(correction_net_max_t, 0, kSkipTimesteps, where, "correction_net_max_t");
  check_input(correction_net_frames % 2 == 1, where,
              "correction_net_frames must be odd (a kernel centred on its frame), got " +
                  std::to_string(correction_net_frames));
  check_input(
      std::isfinite(correction_net_data_std) && correction_net_data_std > 0.0 && correction_net_data_std <= 10.0, where,
      "correction_net_data_std = " + std::to_string(correction_net_data_std) + " is outside (0, 10]");
  check_input(correction_net_width == 0 || (!any_skip() && learned_filter_taps == 0), where,
              "correction_net_width, the learned filter and the input skips all correct the output from x_t: "
              "choose one");
}

}  // namespace pcmdm
