#include "eval/motion_clip.h"

#include <cmath>
#include <set>
#include <unordered_map>

#include "io/safetensors.h"
#include "io/safetensors_checksum.h"
#include "text/safetensors_torch.h"
#include "text/sinusoidal_positions.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"
#include "util/json_fields.h"

namespace pcmdm {
namespace {

constexpr const char* kFormat = "pcmdm-evaluator-1";

}  // namespace

MotionClipConfig MotionClipConfig::small() { return MotionClipConfig{}; }

MotionClipConfig MotionClipConfig::paper() {
  MotionClipConfig c;
  c.latent_dim = 512, c.num_heads = 8, c.ff_dim = 768, c.num_layers = 6, c.embed_dim = 256;
  return c;
}

MotionClipConfig MotionClipConfig::authors() {
  MotionClipConfig c;
  c.latent_dim = 256, c.num_heads = 4, c.ff_dim = 1024, c.num_layers = 8, c.embed_dim = 256;
  return c;
}

MotionClipConfig MotionClipConfig::preset(const std::string& name, const std::string& where) {
  if (name == "small") return small();
  if (name == "paper") return paper();
  if (name == "authors") return authors();
  fail_input(where, "unknown evaluator size '" + name + "' (expected small, paper or authors)");
}

nlohmann::json MotionClipConfig::to_json() const {
  return {{"feature_dim", feature_dim}, {"latent_dim", latent_dim}, {"num_heads", num_heads},
          {"ff_dim", ff_dim},           {"num_layers", num_layers}, {"dropout", dropout},
          {"embed_dim", embed_dim},     {"max_frames", max_frames}, {"temperature", temperature},
          {"text", text.to_json()}};
}

MotionClipConfig MotionClipConfig::from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object(), where, "evaluator config must be a JSON object");
  static const std::set<std::string> known = {"feature_dim", "latent_dim", "num_heads", "ff_dim",
                                              "num_layers",  "dropout",    "embed_dim", "max_frames",
                                              "temperature", "text",       "preset"};
  for (const auto& [key, value] : j.items())
    check_input(known.count(key) || key.rfind('_', 0) == 0, where, "unknown evaluator config key \"" + key + "\"");
  MotionClipConfig c =
      j.contains("preset") && j["preset"].is_string() ? preset(j["preset"].get<std::string>(), where) : small();
  const std::string what = "evaluator";
  using C = MotionClipConfig;
  read_positive_int_fields<C>(j, c,
                              {{"feature_dim", &C::feature_dim},
                               {"latent_dim", &C::latent_dim},
                               {"num_heads", &C::num_heads},
                               {"ff_dim", &C::ff_dim},
                               {"num_layers", &C::num_layers},
                               {"embed_dim", &C::embed_dim},
                               {"max_frames", &C::max_frames}},
                              where, what);
  c.dropout = unit_fraction_field(j, "dropout", c.dropout, where, what);
  if (j.contains("temperature")) {
    check_input(j["temperature"].is_number() && j["temperature"] > 0.0, where, "evaluator \"temperature\" must be > 0");
    c.temperature = j["temperature"];
  }
  if (j.contains("text")) c.text = BuiltinTextEncoderConfig::from_json(j["text"], where);
  c.text.dim = c.embed_dim;
  check_input(c.latent_dim % 2 == 0, where, "evaluator \"latent_dim\" must be even (sinusoidal positions)");
  check_input(c.latent_dim % c.num_heads == 0, where, "evaluator \"latent_dim\" must be divisible by \"num_heads\"");
  return c;
}

// ---- motion encoder ----

MotionEncoderImpl::MotionEncoderImpl(const MotionClipConfig& c) {
  input_proj_ = register_module("input_proj", torch::nn::Linear(c.feature_dim, c.latent_dim));
  cls_token_ = register_parameter("cls_token", torch::randn({1, 1, c.latent_dim}) * 0.02);
  positions_ = register_buffer("positions", sinusoidal_positions(c.max_frames + 1, c.latent_dim));
  auto layer = torch::nn::TransformerEncoderLayerOptions(c.latent_dim, c.num_heads)
                   .dim_feedforward(c.ff_dim)
                   .dropout(c.dropout)
                   .activation(torch::kGELU);
  encoder_ = register_module("encoder",
                             torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(layer, c.num_layers)));
  output_proj_ = register_module("output_proj", torch::nn::Linear(c.latent_dim, c.embed_dim));
}

torch::Tensor MotionEncoderImpl::forward(const torch::Tensor& features, const torch::Tensor& frame_mask) {
  const int64_t B = features.size(0), T = features.size(1);
  if (T + 1 > positions_.size(0))
    fail_input("evaluator", std::to_string(T) + " frames exceed the evaluator's max_frames " +
                                std::to_string(positions_.size(0) - 1));
  torch::Tensor x = torch::cat({cls_token_.expand({B, 1, cls_token_.size(2)}), input_proj_(features)}, 1);
  x = x + positions_.slice(0, 0, T + 1).unsqueeze(0);
  const torch::Tensor keep = torch::cat({torch::ones({B, 1}, frame_mask.options()), frame_mask}, 1);
  x = encoder_->forward(x.transpose(0, 1), /*src_mask=*/{}, /*src_key_padding_mask=*/keep.logical_not());
  return output_proj_(x[0]);  // the CLS token
}

// ---- the two towers ----

MotionClipImpl::MotionClipImpl(const MotionClipConfig& config, WordTokenizer tokenizer) : config_(config) {
  config_.text.dim = config_.embed_dim;
  motion_encoder_ = register_module("motion_encoder", MotionEncoder(config_));
  text_encoder_ = register_module("text_encoder", BuiltinTextEncoder(config_.text, std::move(tokenizer)));
}

torch::Device MotionClipImpl::device() const { return parameters().front().device(); }

torch::Tensor MotionClipImpl::encode_motion(const torch::Tensor& features, const torch::Tensor& frame_mask) {
  return torch::nn::functional::normalize(motion_encoder_(features, frame_mask),
                                          torch::nn::functional::NormalizeFuncOptions().dim(1));
}

torch::Tensor MotionClipImpl::encode_text(const std::vector<std::string>& texts) {
  return torch::nn::functional::normalize(text_encoder_->encode(texts),
                                          torch::nn::functional::NormalizeFuncOptions().dim(1));
}

torch::Tensor MotionClipImpl::contrastive_loss(const torch::Tensor& motion_emb, const torch::Tensor& text_emb,
                                               const std::vector<std::string>& keys) const {
  const int64_t B = motion_emb.size(0);
  std::unordered_map<std::string, int64_t> ids;
  std::vector<int64_t> label(B);
  for (int64_t i = 0; i < B; ++i) label[i] = ids.emplace(keys[i], int64_t(ids.size())).first->second;
  const torch::Tensor l = torch::tensor(label).to(motion_emb.device());
  torch::Tensor positives = (l.unsqueeze(0) == l.unsqueeze(1)).to(motion_emb.dtype());
  positives = positives / positives.sum(1, true);  // uniform target over the matching rows
  const torch::Tensor logits = motion_emb.matmul(text_emb.t()) / config_.temperature;
  const torch::Tensor m2t = -(positives * torch::log_softmax(logits, 1)).sum(1).mean();
  const torch::Tensor t2m = -(positives * torch::log_softmax(logits.t(), 1)).sum(1).mean();
  return 0.5 * (m2t + t2m);
}

// ---- the folder ----

std::pair<torch::Tensor, torch::Tensor> pad_motions(const std::vector<torch::Tensor>& rows) {
  int64_t longest = 0;
  for (const auto& r : rows) longest = std::max(longest, r.size(0));
  const int64_t D = rows.front().size(1);
  torch::Tensor x = torch::zeros({int64_t(rows.size()), longest, D});
  torch::Tensor mask = torch::zeros({int64_t(rows.size()), longest}, torch::kBool);
  for (size_t i = 0; i < rows.size(); ++i) {
    x[int64_t(i)].slice(0, 0, rows[i].size(0)).copy_(rows[i]);
    mask[int64_t(i)].slice(0, 0, rows[i].size(0)).fill_(true);
  }
  return {x, mask};
}

torch::Tensor MotionClipEvaluator::embed_motions(const std::vector<std::vector<float>>& features, int batch) {
  torch::NoGradGuard no_grad;
  net->eval();
  const int64_t D = feature_dim();
  const torch::Tensor m = torch::tensor(mean).view({1, D}), s = torch::tensor(std).view({1, D});
  std::vector<torch::Tensor> out;
  for (size_t begin = 0; begin < features.size(); begin += size_t(batch)) {
    std::vector<torch::Tensor> rows;
    for (size_t i = begin; i < std::min(features.size(), begin + size_t(batch)); ++i) {
      const auto& f = features[i];
      if (f.empty() || f.size() % size_t(D) != 0) fail_internal("embed_motions: features are not rows of dim floats");
      rows.push_back((torch::tensor(f).view({int64_t(f.size()) / D, D}) - m) / s);
    }
    auto [x, mask] = pad_motions(rows);
    out.push_back(net->encode_motion(x.to(net->device()), mask.to(net->device())).to(torch::kCPU));
  }
  return torch::cat(out, 0);
}

torch::Tensor MotionClipEvaluator::embed_texts(const std::vector<std::string>& texts, int batch) {
  torch::NoGradGuard no_grad;
  net->eval();
  std::vector<torch::Tensor> out;
  for (size_t begin = 0; begin < texts.size(); begin += size_t(batch)) {
    const std::vector<std::string> chunk(texts.begin() + begin, texts.begin() + std::min(texts.size(), begin + batch));
    out.push_back(net->encode_text(chunk).to(torch::kCPU));
  }
  return torch::cat(out, 0);
}

void MotionClipEvaluator::save(const std::string& dir) const {
  make_directories(dir);
  SafeTensorsFile weights = module_state(*net, "net.");
  weights.tensors["normalization.mean"] = SafeTensor::from_float(mean, {int64_t(mean.size())});
  weights.tensors["normalization.std"] = SafeTensor::from_float(std, {int64_t(std.size())});
  weights.metadata["pcmdm.crc32"] = std::to_string(safetensors_checksum(weights));
  weights.metadata["format"] = kFormat;
  nlohmann::json j;
  j["format"] = kFormat;
  j["config"] = net->config().to_json();
  j["text_encoder"] = net->text_encoder().to_json();
  j["fps"] = fps;
  j["dataset"] = dataset;
  j["provenance"] = provenance;
  j["test_retrieval"] = test_retrieval;
  write_safetensors(dir + "/evaluator.safetensors", weights);  // the description last: it marks completion
  write_file_atomic(dir + "/evaluator.json", j.dump(2) + "\n");
}

MotionClipEvaluator MotionClipEvaluator::load(const std::string& dir, torch::Device device) {
  const std::string json_path = dir + "/evaluator.json", weights_path = dir + "/evaluator.safetensors";
  check_input(file_exists(json_path), dir,
              "not an evaluator folder (no evaluator.json; train one with "
              "`pcmdm train-evaluator`)");
  nlohmann::json j = read_json_file(json_path);
  MotionClipEvaluator ev;
  try {
    check_input(j.value("format", "") == kFormat, json_path, "not a pcmdm evaluator (format)");
    const MotionClipConfig config = MotionClipConfig::from_json(j.at("config"), json_path);
    const auto& text = j.at("text_encoder");
    check_input(text.contains("vocabulary"), json_path, "the text encoder has no vocabulary");
    ev.net = MotionClip(config, WordTokenizer::from_json(text.at("vocabulary"), json_path));
    ev.fps = j.at("fps");
    ev.dataset = j.value("dataset", "");
    ev.provenance = j.value("provenance", nlohmann::json::object());
    ev.test_retrieval = j.value("test_retrieval", nlohmann::json());
  } catch (const nlohmann::json::exception& e) {
    fail_input(json_path, std::string("bad evaluator description: ") + e.what());
  }
  const SafeTensorsFile weights = read_safetensors(weights_path);
  auto crc = weights.metadata.find("pcmdm.crc32");
  check_input(crc != weights.metadata.end() && crc->second == std::to_string(safetensors_checksum(weights)),
              weights_path, "checksum mismatch: the file is corrupted");
  load_module_state(*ev.net, weights, weights_path, "net.");
  ev.mean = weights.at("normalization.mean", weights_path).as_float();
  ev.std = weights.at("normalization.std", weights_path).as_float();
  check_input(int(ev.mean.size()) == ev.feature_dim() && ev.std.size() == ev.mean.size(), weights_path,
              "normalisation statistics have the wrong size");
  ev.net->to(device);
  ev.net->eval();
  return ev;
}

}  // namespace pcmdm
