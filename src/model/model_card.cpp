#include "model/model_card.h"

#include <cstdio>

#include "text/builtin_text_encoder.h"
#include "text/word_bridge.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using nlohmann::json;

int64_t parameter_count(const torch::nn::Module& m) {
  int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

std::string join(const json& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w.get<std::string>();
  return out;
}

std::string text_of(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

}  // namespace

json model_card(const MotionModel& model) {
  json card;
  const DenoiserConfig& c = model.config;
  card["architecture"] = c.past_frames > 0 ? "pcmdm" : "mdm";
  card["denoiser"] = {{"latent_dim", c.latent_dim}, {"num_layers", c.num_layers},   {"num_heads", c.num_heads},
                      {"ff_dim", c.ff_dim},         {"past_frames", c.past_frames}, {"feature_dim", c.feature_dim}};
  const json net =
      c.to_json();  // the skips, time_film, the learned filter and the correction net, written only when on
  for (const char* skip :
       {"input_skip", "skip_data_std", "skip_smooth_frames", "skip_root_data_std", "time_film", "pre_ln",
        "learned_filter_taps", "learned_filter_data_std", "learned_filter_time_basis", "correction_net_width",
        "correction_net_frames", "correction_net_data_std", "correction_net_max_t"})
    if (net.contains(skip)) card["denoiser"][skip] = net[skip];
  card["parameters"] = {{"denoiser", parameter_count(*model.denoiser)},
                        {"text_encoder", model.text_module ? parameter_count(*model.text_module) : 0}};
  json text = {{"kind", "other"}};
  if (auto* builtin = dynamic_cast<const BuiltinTextEncoderImpl*>(model.text_module.get())) {
    const auto& words = builtin->tokenizer().words();
    text = {{"kind", "builtin"}, {"dim", builtin->dim()}, {"vocabulary_size", words.size()}, {"words", words}};
    try {
      const WordBridge bridge(words, system_wordnet());
      text["actions"] = bridge.model_words().actions;
      text["styles"] = bridge.model_words().styles;
      text["everyday_words"] = "read through WordNet (" + WordNet::default_dir() + ")";
    } catch (const Error& e) {  // no WordNet: the words, ungrouped
      text["everyday_words"] = std::string("off: ") + e.what();
    }
  }
  card["text_encoder"] = text;
  card["fps"] = model.fps;
  card["segments"] = {{"min_frames", model.min_frames},
                      {"max_frames", model.max_frames},
                      {"min_seconds", model.min_frames / model.fps},
                      {"max_seconds", model.max_frames / model.fps}};
  const Skeleton& s = model.skeleton;
  card["skeleton"] = {{"joints", s.n_joints()},
                      {"root", s.names.empty() ? "" : s.names[0]},
                      {"up_axis", s.up_axis == 1   ? "Y"
                                  : s.up_axis == 2 ? "Z"
                                                   : "X"},
                      {"metres_per_unit", s.metres_per_unit},
                      {"joint_names", s.names}};
  const json& p = model.provenance;
  json training;
  if (p.contains("step")) training["steps"] = p["step"];
  if (p.contains("recent_loss")) training["recent_loss"] = p["recent_loss"];
  if (p.contains("train") && p["train"].is_object())
    for (const char* k : {"batch_size", "lr", "samples", "history"})
      if (p["train"].contains(k)) training[k] = p["train"][k];
  if (p.contains("data") && p["data"].is_object()) {
    for (const char* k : {"name", "clips", "pairs"})
      if (p["data"].contains(k)) training[std::string("data_") + k] = p["data"][k];
    if (p["data"].contains("licence")) card["licence"] = p["data"]["licence"];
  }
  card["training"] = training;
  if (!card.contains("licence")) card["licence"] = "not recorded in model.json (see the training data's licence)";
  return card;
}

std::string model_card_text(const json& card) {
  std::string out;
  auto line = [&](const std::string& key, const std::string& value) { out += key + ": " + value + "\n"; };
  const json& d = card["denoiser"];
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s denoiser, latent %d, %d layers, %d heads, FF %d, past frames %d",
                card["architecture"].get<std::string>().c_str(), d["latent_dim"].get<int>(), d["num_layers"].get<int>(),
                d["num_heads"].get<int>(), d["ff_dim"].get<int>(), d["past_frames"].get<int>());
  std::string arch = buf;
  if (d.value("input_skip", false)) arch += ", input skip";
  if (d.value("skip_data_std", 0.0) > 0) {
    std::snprintf(buf, sizeof buf, ", Wiener blend sd %g", d["skip_data_std"].get<double>());
    arch += buf;
    if (d.value("skip_root_data_std", 0.0) > 0) {
      std::snprintf(buf, sizeof buf, " (root %g)", d["skip_root_data_std"].get<double>());
      arch += buf;
    }
    if (d.value("skip_smooth_frames", 0.0) > 0) {
      std::snprintf(buf, sizeof buf, " smoothed over up to %g frames", d["skip_smooth_frames"].get<double>());
      arch += buf;
    }
  }
  if (d.value("time_film", false)) arch += ", noise level on every frame (time_film)";
  if (d.value("pre_ln", false)) arch += ", pre-LN stack (pre_ln)";
  if (d.value("learned_filter_taps", 0) > 0)
    arch += ", learned filter of " + std::to_string(d["learned_filter_taps"].get<int>()) + " frames on x_t";
  if (d.value("learned_filter_data_std", 0.0) > 0) {
    std::snprintf(buf, sizeof buf, " gated by sd %g", d["learned_filter_data_std"].get<double>());
    arch += buf;
  }
  if (d.value("learned_filter_time_basis", false)) arch += " (taps also from sin(t))";
  if (d.value("correction_net_width", 0) > 0) {
    std::snprintf(buf, sizeof buf, ", correction net of %d channels over %d frames on x_t (sd %g)",
                  d["correction_net_width"].get<int>(), d["correction_net_frames"].get<int>(),
                  d["correction_net_data_std"].get<double>());
    arch += buf;
    if (d.value("correction_net_max_t", 0) > 0)
      arch += " below t = " + std::to_string(d["correction_net_max_t"].get<int>());
  }
  line("architecture", arch);
  const json& n = card["parameters"];
  std::snprintf(buf, sizeof buf, "%.2f M (denoiser %.2f M, text encoder %.2f M)",
                (n["denoiser"].get<double>() + n["text_encoder"].get<double>()) / 1e6,
                n["denoiser"].get<double>() / 1e6, n["text_encoder"].get<double>() / 1e6);
  line("parameters", buf);
  const json& t = card["text_encoder"];
  if (t["kind"] == "builtin") {
    line("text encoder", "built-in (trained with the denoiser), closed vocabulary of " +
                             std::to_string(t["vocabulary_size"].get<int>()) + " words");
    if (t.contains("actions")) line("actions", join(t["actions"]));
    if (t.contains("styles")) line("styles", join(t["styles"]));
    line("all words", join(t["words"]));
    line("everyday words", t["everyday_words"].get<std::string>());
  } else {
    line("text encoder", "open vocabulary");
  }
  const json& s = card["segments"];
  std::snprintf(buf, sizeof buf, "%d to %d frames (%.2f to %.2f s); longer prompts are generated as several windows",
                s["min_frames"].get<int>(), s["max_frames"].get<int>(), s["min_seconds"].get<double>(),
                s["max_seconds"].get<double>());
  line("trained segments", buf);
  std::snprintf(buf, sizeof buf, "%g", card["fps"].get<double>());
  line("fps", buf);
  const json& k = card["skeleton"];
  std::snprintf(buf, sizeof buf, "%d joints, root %s, %s up, %g m per unit", k["joints"].get<int>(),
                k["root"].get<std::string>().c_str(), k["up_axis"].get<std::string>().c_str(),
                k["metres_per_unit"].get<double>());
  line("skeleton", buf);
  std::string training;
  for (const auto& [key, value] : card["training"].items())
    training += (training.empty() ? "" : ", ") + key + " " + text_of(value);
  line("training", training.empty() ? "not recorded" : training);
  line("licence", text_of(card["licence"]));
  return out;
}

}  // namespace pcmdm
