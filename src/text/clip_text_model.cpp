#include "text/clip_text_model.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "text/safetensors_torch.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"

namespace pcmdm {
namespace {

using torch::nn::Module;

std::string layer_name(int64_t i) { return "text_model.encoder.layers." + std::to_string(i); }

const SafeTensor& matrix(const SafeTensorsFile& w, const std::string& name, const std::string& where) {
  const SafeTensor& t = w.at(name, where);
  check_input(t.shape.size() == 2, where,
              "tensor '" + name + "' must be a matrix, has " + std::to_string(t.shape.size()) + " dimensions");
  return t;
}

// The text part of a Hugging Face config.json: CLIPConfig nests it under "text_config".
nlohmann::json text_config_of(const nlohmann::json& hf) {
  if (!hf.is_object()) return nlohmann::json::object();
  if (hf.contains("text_config") && hf["text_config"].is_object()) return hf["text_config"];
  return hf;
}

}  // namespace

ClipEncoderLayerImpl::ClipEncoderLayerImpl(const ClipTextConfig& c)
    : num_heads_(c.num_heads), quick_gelu_(c.quick_gelu) {
  auto self_attn = register_module("self_attn", std::make_shared<Module>());
  q_proj_ = self_attn->register_module("q_proj", torch::nn::Linear(c.width, c.width));
  k_proj_ = self_attn->register_module("k_proj", torch::nn::Linear(c.width, c.width));
  v_proj_ = self_attn->register_module("v_proj", torch::nn::Linear(c.width, c.width));
  out_proj_ = self_attn->register_module("out_proj", torch::nn::Linear(c.width, c.width));
  auto ln = [&](const char* name) {
    return register_module(name, torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.width}).eps(c.layer_norm_eps)));
  };
  layer_norm1_ = ln("layer_norm1");
  auto mlp = register_module("mlp", std::make_shared<Module>());
  fc1_ = mlp->register_module("fc1", torch::nn::Linear(c.width, c.mlp_dim));
  fc2_ = mlp->register_module("fc2", torch::nn::Linear(c.mlp_dim, c.width));
  layer_norm2_ = ln("layer_norm2");
}

// softmax(q k^T / sqrt(d_head) + causal_mask) v, per head, then out_proj.
torch::Tensor ClipEncoderLayerImpl::attention(const torch::Tensor& x, const torch::Tensor& causal_mask) {
  const int64_t B = x.size(0), L = x.size(1), W = x.size(2), d_head = W / num_heads_;
  auto heads = [&](const torch::Tensor& t) { return t.view({B, L, num_heads_, d_head}).transpose(1, 2); };
  torch::Tensor q = heads(q_proj_(x)), k = heads(k_proj_(x)), v = heads(v_proj_(x));
  torch::Tensor scores = torch::matmul(q, k.transpose(-1, -2)) / std::sqrt(double(d_head)) + causal_mask;
  torch::Tensor mixed = torch::matmul(torch::softmax(scores, -1), v);  // [B, H, L, d_head]
  return out_proj_(mixed.transpose(1, 2).reshape({B, L, W}));
}

torch::Tensor ClipEncoderLayerImpl::mlp(const torch::Tensor& x) {
  torch::Tensor h = fc1_(x);
  h = quick_gelu_ ? h * torch::sigmoid(1.702 * h) : torch::gelu(h);
  return fc2_(h);
}

torch::Tensor ClipEncoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& causal_mask) {
  torch::Tensor h = x + attention(layer_norm1_(x), causal_mask);
  return h + mlp(layer_norm2_(h));
}

ClipTextModelImpl::ClipTextModelImpl(const ClipTextConfig& c) : config_(c) {
  if (c.width % c.num_heads != 0)
    fail_internal("ClipTextModel: width " + std::to_string(c.width) + " not divisible by " +
                  std::to_string(c.num_heads) + " heads");
  auto text_model = register_module("text_model", std::make_shared<Module>());
  auto embeddings = text_model->register_module("embeddings", std::make_shared<Module>());
  token_embedding_ = embeddings->register_module("token_embedding", torch::nn::Embedding(c.vocab_size, c.width));
  position_embedding_ =
      embeddings->register_module("position_embedding", torch::nn::Embedding(c.context_length, c.width));
  auto encoder = text_model->register_module("encoder", std::make_shared<Module>());
  auto layers = encoder->register_module("layers", torch::nn::ModuleList());
  for (int64_t i = 0; i < c.num_layers; ++i) {
    layers_.push_back(ClipEncoderLayer(c));
    layers->push_back(layers_.back());
  }
  final_layer_norm_ = text_model->register_module(
      "final_layer_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.width}).eps(c.layer_norm_eps)));
  text_projection_ = register_module(
      "text_projection", torch::nn::Linear(torch::nn::LinearOptions(c.width, c.projection_dim).bias(false)));
}

torch::Tensor ClipTextModelImpl::hidden_states(const torch::Tensor& ids) {
  const int64_t L = ids.size(1);
  if (L > config_.context_length)
    fail_internal("ClipTextModel: " + std::to_string(L) + " tokens exceed the context length " +
                  std::to_string(config_.context_length));
  torch::Tensor positions = torch::arange(L, ids.options());
  torch::Tensor x = token_embedding_(ids) + position_embedding_(positions).unsqueeze(0);
  torch::Tensor causal_mask = torch::full({L, L}, -std::numeric_limits<float>::infinity(), x.options()).triu(1);
  for (auto& layer : layers_) x = layer->forward(x, causal_mask);
  return final_layer_norm_(x);
}

torch::Tensor ClipTextModelImpl::forward(const torch::Tensor& ids) {
  torch::Tensor x = hidden_states(ids);
  torch::Tensor eot = ids.argmax(-1);  // <|endoftext|> has the largest id
  torch::Tensor pooled = x.index({torch::arange(x.size(0), eot.options()), eot});
  return text_projection_(pooled);
}

ClipTextConfig clip_text_config_from_weights(const SafeTensorsFile& w, const std::string& where,
                                             const nlohmann::json& hf_config) {
  ClipTextConfig c;
  const SafeTensor& tokens = matrix(w, "text_model.embeddings.token_embedding.weight", where);
  const SafeTensor& positions = matrix(w, "text_model.embeddings.position_embedding.weight", where);
  c.vocab_size = tokens.shape[0];
  c.width = tokens.shape[1];
  c.context_length = positions.shape[0];
  c.num_layers = 0;
  while (w.has(layer_name(c.num_layers) + ".self_attn.q_proj.weight")) ++c.num_layers;
  check_input(c.num_layers > 0, where,
              "missing tensor '" + layer_name(0) + ".self_attn.q_proj.weight' (no text encoder layers)");
  c.mlp_dim = matrix(w, layer_name(0) + ".mlp.fc1.weight", where).shape[0];
  c.projection_dim = matrix(w, "text_projection.weight", where).shape[0];
  c.num_heads = std::max<int64_t>(1, c.width / 64);

  const nlohmann::json tc = text_config_of(hf_config);
  if (tc.contains("num_attention_heads")) {
    check_input(tc["num_attention_heads"].is_number_integer() && tc["num_attention_heads"].get<int64_t>() > 0, where,
                "config \"num_attention_heads\" must be a positive integer");
    c.num_heads = tc["num_attention_heads"].get<int64_t>();
  }
  if (tc.contains("layer_norm_eps") && tc["layer_norm_eps"].is_number()) c.layer_norm_eps = tc["layer_norm_eps"];
  if (tc.contains("hidden_act")) {
    const std::string act = tc["hidden_act"].is_string() ? tc["hidden_act"].get<std::string>() : "";
    check_input(act == "quick_gelu" || act == "gelu", where,
                "config \"hidden_act\" must be \"quick_gelu\" or \"gelu\", found " + tc["hidden_act"].dump());
    c.quick_gelu = act == "quick_gelu";
  }
  check_input(
      c.width % c.num_heads == 0, where,
      "width " + std::to_string(c.width) + " is not divisible by " + std::to_string(c.num_heads) + " attention heads");
  return c;
}

ClipTextModel load_clip_text_model(const std::string& path, int64_t num_heads) {
  const SafeTensorsFile weights = read_safetensors(path, [](const std::string& name) {
    return name.rfind("text_model.", 0) == 0 || name.rfind("text_projection.", 0) == 0;
  });
  nlohmann::json hf_config = nullptr;
  const std::string config_path = (std::filesystem::path(path).parent_path() / "config.json").string();
  if (file_exists(config_path)) {
    hf_config = read_json_file(config_path);
  }
  if (num_heads > 0) {
    hf_config = text_config_of(hf_config);
    hf_config["num_attention_heads"] = num_heads;
  }
  ClipTextModel model(clip_text_config_from_weights(weights, path, hf_config));
  load_module_state(*model, weights, path, "", /*strict=*/false);  // e.g. position_ids buffers are extra
  return model;
}

}  // namespace pcmdm
