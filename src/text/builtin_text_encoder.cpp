#include "text/builtin_text_encoder.h"

#include <cmath>

#include "text/safetensors_torch.h"
#include "text/sinusoidal_positions.h"
#include "util/error.h"
#include "util/json_fields.h"

namespace pcmdm {
namespace {

constexpr const char* kMetadataKey = "pcmdm.text_encoder";

}  // namespace

nlohmann::json BuiltinTextEncoderConfig::to_json() const {
  return {{"word_dim", word_dim}, {"num_layers", num_layers}, {"num_heads", num_heads},
          {"ff_dim", ff_dim},     {"dropout", dropout},       {"dim", dim}};
}

BuiltinTextEncoderConfig BuiltinTextEncoderConfig::from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object(), where, "text encoder config must be a JSON object");
  BuiltinTextEncoderConfig c;
  const std::string what = "text encoder";
  using C = BuiltinTextEncoderConfig;
  read_positive_int_fields<C>(j, c,
                              {{"word_dim", &C::word_dim},
                               {"num_layers", &C::num_layers},
                               {"num_heads", &C::num_heads},
                               {"ff_dim", &C::ff_dim},
                               {"dim", &C::dim}},
                              where, what);
  c.dropout = unit_fraction_field(j, "dropout", c.dropout, where, what);
  check_input(c.word_dim % 2 == 0, where, "text encoder \"word_dim\" must be even (sinusoidal positions)");
  check_input(c.word_dim % c.num_heads == 0, where,
              "text encoder \"word_dim\" " + std::to_string(c.word_dim) + " is not divisible by \"num_heads\" " +
                  std::to_string(c.num_heads));
  return c;
}

BuiltinTextEncoderImpl::BuiltinTextEncoderImpl(const BuiltinTextEncoderConfig& config, WordTokenizer tokenizer)
    : config_(config), tokenizer_(std::move(tokenizer)) {
  config_ = BuiltinTextEncoderConfig::from_json(config.to_json(), "text encoder config");  // validates
  word_embedding_ = register_module(
      "word_embedding",
      torch::nn::Embedding(
          torch::nn::EmbeddingOptions(tokenizer_.vocab_size(), config_.word_dim).padding_idx(WordTokenizer::kPad)));
  positions_ = register_buffer("positions", sinusoidal_positions(tokenizer_.max_words(), config_.word_dim));
  auto layer = torch::nn::TransformerEncoderLayerOptions(config_.word_dim, config_.num_heads)
                   .dim_feedforward(config_.ff_dim)
                   .dropout(config_.dropout)
                   .activation(torch::kGELU);
  encoder_ = register_module(
      "encoder", torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(layer, config_.num_layers)));
  out_proj_ = register_module("out_proj", torch::nn::Linear(config_.word_dim, config_.dim));
}

torch::Tensor BuiltinTextEncoderImpl::forward(const torch::Tensor& token_ids, const torch::Tensor& mask) {
  const int64_t length = token_ids.size(1);
  if (length > positions_.size(0))
    fail_internal("text encoder: " + std::to_string(length) + " tokens exceed max_words " +
                  std::to_string(positions_.size(0)));
  torch::Tensor x = word_embedding_(token_ids) + positions_.slice(0, 0, length).unsqueeze(0);  // [B, L, E]
  x = encoder_->forward(x.transpose(0, 1), /*src_mask=*/{}, /*src_key_padding_mask=*/mask.logical_not())
          .transpose(0, 1);
  torch::Tensor m = mask.unsqueeze(-1).to(x.dtype());
  torch::Tensor pooled = (x * m).sum(1) / m.sum(1).clamp_min(1.0);  // mean over the words only
  return out_proj_(pooled);
}

torch::Device BuiltinTextEncoderImpl::device() const { return out_proj_->weight.device(); }

WordTokenizer::Batch BuiltinTextEncoderImpl::tokenize(const std::vector<std::string>& texts) const {
  WordTokenizer::Batch batch = tokenizer_.encode_batch(texts);
  batch.ids = batch.ids.to(device());
  batch.mask = batch.mask.to(device());
  return batch;
}

torch::Tensor BuiltinTextEncoderImpl::encode(const std::vector<std::string>& texts) {
  WordTokenizer::Batch batch = tokenize(texts);
  return forward(batch.ids, batch.mask);
}

nlohmann::json BuiltinTextEncoderImpl::to_json() const {
  return {{"config", config_.to_json()}, {"vocabulary", tokenizer_.to_json()}};
}

BuiltinTextEncoder builtin_text_encoder_from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object() && j.contains("config") && j.contains("vocabulary"), where,
              "a built-in text encoder description needs \"config\" and \"vocabulary\"");
  return BuiltinTextEncoder(BuiltinTextEncoderConfig::from_json(j["config"], where),
                            WordTokenizer::from_json(j["vocabulary"], where));
}

void save_builtin_text_encoder(BuiltinTextEncoderImpl& encoder, const std::string& path) {
  SafeTensorsFile file = module_state(encoder);
  file.metadata[kMetadataKey] = encoder.to_json().dump();
  write_safetensors(path, file);
}

BuiltinTextEncoder load_builtin_text_encoder(const std::string& path) {
  const SafeTensorsFile file = read_safetensors(path);
  auto it = file.metadata.find(kMetadataKey);
  check_input(it != file.metadata.end(), path,
              std::string("not a built-in text encoder file (no \"") + kMetadataKey + "\" metadata)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(it->second);
  } catch (const nlohmann::json::exception& e) {
    fail_input(path, std::string("text encoder metadata is not valid JSON: ") + e.what());
  }
  BuiltinTextEncoder encoder = builtin_text_encoder_from_json(j, path);
  load_module_state(*encoder, file, path);
  return encoder;
}

}  // namespace pcmdm
