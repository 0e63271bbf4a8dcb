#include "train/train_config.h"

#include <cmath>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

const char* history_name(HistorySource h) { return h == HistorySource::Model ? "model" : "gt"; }

HistorySource parse_history(const std::string& name, const std::string& where) {
  if (name == "model") return HistorySource::Model;
  if (name == "gt") return HistorySource::GroundTruth;
  fail_input(where, "unknown history source '" + name + "' (expected model or gt)");
}

const char* samples_name(SampleSource s) {
  switch (s) {
    case SampleSource::Clips:
      return "clips";
    case SampleSource::Pairs:
      return "pairs";
    case SampleSource::Both:
      return "both";
  }
  return "pairs";
}

SampleSource parse_samples(const std::string& name, const std::string& where) {
  if (name == "clips") return SampleSource::Clips;
  if (name == "pairs") return SampleSource::Pairs;
  if (name == "both") return SampleSource::Both;
  fail_input(where, "unknown sample source '" + name + "' (expected clips, pairs or both)");
}

nlohmann::json TrainOptions::to_json() const {
  nlohmann::json j = {{"steps", steps},
                      {"batch_size", batch_size},
                      {"lr", lr},
                      {"weight_decay", weight_decay},
                      {"grad_clip", grad_clip},
                      {"text_drop_prob", text_drop_prob},
                      {"history", history_name(history)},
                      {"samples", samples_name(samples)},
                      {"num_timesteps", num_timesteps},
                      {"seed", seed},
                      {"save_every", save_every},
                      {"keep_checkpoints", keep_checkpoints},
                      {"ema_decay", ema_decay},
                      {"warmup_steps", warmup_steps},
                      {"lr_schedule", lr_schedule},
                      {"lr_decay_steps", lr_decay_steps},
                      {"min_lr", min_lr},
                      {"lambda_pos", lambda_pos},
                      {"lambda_vel", lambda_vel},
                      {"lambda_fc", lambda_fc},
                      {"min_snr_gamma", min_snr_gamma},
                      {"history_swap_prob", history_swap_prob},
                      {"history_drop_prob", history_drop_prob},
                      {"balance_texts", balance_texts},
                      {"mirror", mirror},
                      {"val_every", val_every}};
  if (std_floor > 0) j["std_floor"] = std_floor;        // absent = the data set's std, as in older runs
  if (freeze_trained) j["freeze_trained"] = true;       // absent = every weight trains, as in older runs
  if (still_below > 0) j["still_below"] = still_below;  // absent = every sample, as in older runs
  if (!one_shot_actions.empty()) {                      // absent = every pair as prepared
    j["one_shot_actions"] = one_shot_actions;
    j["one_shot_lead"] = one_shot_lead;
  }
  return j;
}

double TrainOptions::lr_at(int64_t step) const {
  double rate = lr;
  if (lr_schedule == "cosine" && lr_decay_steps > 0) {
    const double u = std::min(1.0, double(step) / double(lr_decay_steps));
    rate = min_lr + 0.5 * (lr - min_lr) * (1.0 + std::cos(M_PI * u));
  }
  if (warmup_steps > 0 && step < warmup_steps) rate *= double(step) / double(warmup_steps);
  return rate;
}

namespace {

int64_t json_int(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_number_integer(), where, "\"" + key + "\" must be an integer, got " + v.dump());
  return v.get<int64_t>();
}

double json_number(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_number(), where, "\"" + key + "\" must be a number, got " + v.dump());
  return v.get<double>();
}

bool json_bool(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_boolean(), where, "\"" + key + "\" must be true or false, got " + v.dump());
  return v.get<bool>();
}

std::string json_string(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_string(), where, "\"" + key + "\" must be a string, got " + v.dump());
  return v.get<std::string>();
}

std::vector<std::string> json_strings(const nlohmann::json& v, const std::string& where, const std::string& key) {
  check_input(v.is_array(), where, "\"" + key + "\" must be a list of strings, got " + v.dump());
  std::vector<std::string> out;
  for (const auto& e : v) out.push_back(json_string(e, where, key));
  return out;
}

}  // namespace

TrainOptions TrainOptions::from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object(), where, "training options must be a JSON object");
  TrainOptions o;
  for (const auto& [key, v] : j.items()) {
    if (!key.empty() && key[0] == '_') continue;
    if (key == "steps")
      o.steps = json_int(v, where, key);
    else if (key == "batch_size")
      o.batch_size = int(json_int(v, where, key));
    else if (key == "lr")
      o.lr = json_number(v, where, key);
    else if (key == "weight_decay")
      o.weight_decay = json_number(v, where, key);
    else if (key == "grad_clip")
      o.grad_clip = json_number(v, where, key);
    else if (key == "text_drop_prob")
      o.text_drop_prob = json_number(v, where, key);
    else if (key == "history")
      o.history = parse_history(json_string(v, where, key), where);
    else if (key == "samples")
      o.samples = parse_samples(json_string(v, where, key), where);
    else if (key == "num_timesteps")
      o.num_timesteps = int(json_int(v, where, key));
    else if (key == "seed")
      o.seed = v.is_number_unsigned() ? v.get<uint64_t>() : uint64_t(json_int(v, where, key));
    else if (key == "save_every")
      o.save_every = json_int(v, where, key);
    else if (key == "keep_checkpoints")
      o.keep_checkpoints = int(json_int(v, where, key));
    else if (key == "ema_decay")
      o.ema_decay = json_number(v, where, key);
    else if (key == "warmup_steps")
      o.warmup_steps = json_int(v, where, key);
    else if (key == "lr_schedule")
      o.lr_schedule = json_string(v, where, key);
    else if (key == "lr_decay_steps")
      o.lr_decay_steps = json_int(v, where, key);
    else if (key == "min_lr")
      o.min_lr = json_number(v, where, key);
    else if (key == "lambda_pos")
      o.lambda_pos = json_number(v, where, key);
    else if (key == "lambda_vel")
      o.lambda_vel = json_number(v, where, key);
    else if (key == "lambda_fc")
      o.lambda_fc = json_number(v, where, key);
    else if (key == "min_snr_gamma")
      o.min_snr_gamma = json_number(v, where, key);
    else if (key == "history_swap_prob")
      o.history_swap_prob = json_number(v, where, key);
    else if (key == "history_drop_prob")
      o.history_drop_prob = json_number(v, where, key);
    else if (key == "balance_texts")
      o.balance_texts = json_number(v, where, key);
    else if (key == "mirror")
      o.mirror = json_bool(v, where, key);
    else if (key == "std_floor")
      o.std_floor = json_number(v, where, key);
    else if (key == "freeze_trained")
      o.freeze_trained = json_bool(v, where, key);
    else if (key == "still_below")
      o.still_below = json_number(v, where, key);
    else if (key == "one_shot_actions")
      o.one_shot_actions = json_strings(v, where, key);
    else if (key == "one_shot_lead")
      o.one_shot_lead = int(json_int(v, where, key));
    else if (key == "val_every")
      o.val_every = json_int(v, where, key);
    else
      fail_input(where, "unknown training option \"" + key + "\"");
  }
  o.validate(where);
  return o;
}

void TrainOptions::validate(const std::string& where) const {
  check_input(steps >= 1, where, "steps must be at least 1, got " + std::to_string(steps));
  check_input(batch_size >= 1 && batch_size <= 65536, where,
              "batch size must be 1..65536, got " + std::to_string(batch_size));
  check_input(std::isfinite(lr) && lr > 0 && lr < 1, where, "learning rate must be in (0, 1)");
  check_input(std::isfinite(weight_decay) && weight_decay >= 0 && weight_decay < 1, where,
              "weight decay must be in [0, 1)");
  check_input(std::isfinite(grad_clip) && grad_clip >= 0, where, "gradient clip must be >= 0 (0 = off)");
  check_input(text_drop_prob >= 0 && text_drop_prob <= 1, where, "text drop probability must be in [0, 1]");
  check_input(num_timesteps >= 2 && num_timesteps <= 100000, where, "num_timesteps must be 2..100000");
  check_input(save_every >= 1, where, "save_every must be at least 1");
  check_input(keep_checkpoints >= 1, where, "keep_checkpoints must be at least 1");
  check_input(std::isfinite(ema_decay) && ema_decay >= 0 && ema_decay < 1, where, "ema_decay must be in [0, 1)");
  check_input(warmup_steps >= 0, where, "warmup_steps must be >= 0");
  check_input(lr_schedule == "constant" || lr_schedule == "cosine", where,
              "lr_schedule must be constant or cosine, got '" + lr_schedule + "'");
  check_input(lr_schedule != "cosine" || lr_decay_steps >= 1, where, "a cosine schedule needs lr_decay_steps >= 1");
  check_input(std::isfinite(min_lr) && min_lr >= 0 && min_lr <= lr, where, "min_lr must be in [0, lr]");
  for (double l : {lambda_pos, lambda_vel, lambda_fc})
    check_input(std::isfinite(l) && l >= 0 && l <= 1e6, where, "geometric loss weights must be in [0, 1e6]");
  check_input(std::isfinite(min_snr_gamma) && min_snr_gamma >= 0, where, "min_snr_gamma must be >= 0 (0 = off)");
  check_input(history_swap_prob >= 0 && history_drop_prob >= 0 && history_swap_prob + history_drop_prob <= 1, where,
              "history_swap_prob and history_drop_prob must be >= 0 and sum to at most 1");
  check_input(std::isfinite(balance_texts) && balance_texts >= 0 && balance_texts <= 1, where,
              "balance_texts must be in [0, 1] (0 = off)");
  check_input(std::isfinite(still_below) && still_below >= 0 && still_below < 1, where,
              "still_below must be in [0, 1), a share of the take's typical sweep (0 = off)");
  check_input(one_shot_lead >= 1 && one_shot_lead <= 1000, where, "one_shot_lead must be 1..1000 frames");
  for (const std::string& a : one_shot_actions)
    check_input(!a.empty(), where, "one_shot_actions holds an empty action name");
  check_input(val_every >= 0, where, "val_every must be >= 0 (0 = off)");
  check_input(std::isfinite(std_floor) && std_floor >= 0 && std_floor <= 10, where,
              "std_floor must be in [0, 10] (0 = the data set's std)");
}

nlohmann::json RunConfig::to_json() const {
  return {{"format", "pcmdm-run-1"},
          {"denoiser", denoiser.to_json()},
          {"text_encoder", {{"config", text_encoder.to_json()}, {"vocabulary", vocabulary.to_json()}}},
          {"train", train.to_json()},
          {"data", data}};
}

RunConfig RunConfig::from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object() && j.value("format", "") == "pcmdm-run-1", where, "not a pcmdm run description (format)");
  RunConfig c;
  try {
    c.denoiser = DenoiserConfig::from_json(j.at("denoiser"), where);
    c.text_encoder = BuiltinTextEncoderConfig::from_json(j.at("text_encoder").at("config"), where);
    c.vocabulary = WordTokenizer::from_json(j.at("text_encoder").at("vocabulary"), where);
    c.train = TrainOptions::from_json(j.at("train"), where);
    c.data = j.value("data", nlohmann::json::object());
  } catch (const nlohmann::json::exception& e) {
    fail_input(where, std::string("bad run description: ") + e.what());
  }
  return c;
}

RunConfig apply_config_file(RunConfig base, const nlohmann::json& file, const std::string& where) {
  check_input(file.is_object(), where, "a config file must hold a JSON object");
  if (!file.contains("denoiser") && !file.contains("text_encoder") && !file.contains("train")) {
    base.denoiser = DenoiserConfig::from_json(file, where);  // flat DenoiserConfig keys
    return base;
  }
  // A section's keys override the base's: on --resume, {"train": {"min_lr": 4e-5}} changes only that.
  auto over = [](const nlohmann::json& base_section, const nlohmann::json& section, const std::string& name) {
    check_input(section.is_object(), name, "must be a JSON object");
    nlohmann::json merged = base_section;
    merged.update(section);
    return merged;
  };
  for (const auto& [key, v] : file.items()) {
    if (!key.empty() && key[0] == '_') continue;
    const std::string name = where + ": " + key;
    if (key == "denoiser")
      base.denoiser = DenoiserConfig::from_json(over(base.denoiser.to_json(), v, name), name);
    else if (key == "text_encoder")
      base.text_encoder = BuiltinTextEncoderConfig::from_json(over(base.text_encoder.to_json(), v, name), name);
    else if (key == "train")
      base.train = TrainOptions::from_json(over(base.train.to_json(), v, name), name);
    else
      fail_input(where, "unknown key \"" + key + "\" (expected denoiser, text_encoder, train)");
  }
  return base;
}

std::string resume_conflict(const RunConfig& stored, const RunConfig& resumed) {
  // The first key whose value differs, named: "lr: the run has 0.0001, this command asks for 0.01".
  auto differs = [](const nlohmann::json& a, const nlohmann::json& b, const std::string& what) {
    if (a == b) return std::string();
    for (const auto& [key, v] : a.items())
      if (!b.contains(key) || b.at(key) != v)
        return what + " \"" + key + "\" differs: the run has " + v.dump() + ", this command asks for " +
               (b.contains(key) ? b.at(key).dump() : std::string("none"));
    for (const auto& [key, v] : b.items())  // a key the stored run does not have at all
      if (!a.contains(key))
        return what + " \"" + key + "\" differs: the run has none, this command asks for " + v.dump();
    return what + " differs";
  };
  nlohmann::json a = stored.train.to_json(), b = resumed.train.to_json();
  // The schedule, the loss's weights, the text balance, the mirror images, the held poses left out
  // and which weights train may change: none shapes the checkpoint's state, and the data order is a
  // function of (seed, step, balance, mirror, still_below, one-shot cuts), so a resumed run with new values is an exact
  // fine-tuning branch of the stored one.
  for (const char* free_key :
       {"steps", "save_every", "keep_checkpoints", "val_every", "warmup_steps", "lr_schedule", "lr_decay_steps",
        "min_lr", "min_snr_gamma", "lambda_pos", "lambda_vel", "lambda_fc", "balance_texts", "mirror", "freeze_trained",
        "still_below", "one_shot_actions", "one_shot_lead"}) {
    a.erase(free_key);
    b.erase(free_key);
  }
  // So may the moving average's decay, as long as there is one on both sides (the same tensors).
  if (stored.train.ema_decay > 0 && resumed.train.ema_decay > 0) {
    a.erase("ema_decay");
    b.erase("ema_decay");
  }
  const nlohmann::json data_a = {{"fingerprint", stored.data.value("fingerprint", "")}},
                       data_b = {{"fingerprint", resumed.data.value("fingerprint", "")}};
  // An input skip changes what the same weights compute, not their shapes: switching it on is a
  // fine-tuning branch too. So is switching time_film, the learned filter or the correction net on (their weights
  // start at zero); switching them off would drop trained weights, which the checkpoint's loader
  // refuses.
  nlohmann::json net_a = stored.denoiser.to_json(), net_b = resumed.denoiser.to_json();
  if (!stored.denoiser.time_film) net_b.erase("time_film");
  if (stored.denoiser.learned_filter_taps == 0) net_b.erase("learned_filter_taps");
  if (!stored.denoiser.learned_filter_time_basis) net_b.erase("learned_filter_time_basis");
  if (stored.denoiser.correction_net_width == 0)
    for (const char* key : {"correction_net_width", "correction_net_frames", "correction_net_data_std"})
      net_b.erase(key);
  for (const char* skip_key : {"input_skip", "skip_data_std", "skip_smooth_frames", "skip_root_data_std",
                               "learned_filter_data_std", "correction_net_max_t"}) {
    net_a.erase(skip_key);
    net_b.erase(skip_key);
  }
  for (const auto& d : {differs(net_a, net_b, "denoiser config"),
                        differs(stored.text_encoder.to_json(), resumed.text_encoder.to_json(), "text encoder config"),
                        differs(a, b, "training option"), differs(data_a, data_b, "data set")})
    if (!d.empty()) return d;
  return "";
}

}  // namespace pcmdm
