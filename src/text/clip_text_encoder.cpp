#include "text/clip_text_encoder.h"

#include <filesystem>

#include "util/error.h"

namespace pcmdm {

ClipTextEncoder::ClipTextEncoder(ClipTokenizer tokenizer, ClipTextModel model)
    : tokenizer_(std::move(tokenizer)), model_(std::move(model)) {
  check_input(tokenizer_.max_id() < model_->config().vocab_size, "CLIP text encoder",
              "tokenizer ids reach " + std::to_string(tokenizer_.max_id()) + " but the model's token embedding has " +
                  std::to_string(model_->config().vocab_size) + " rows (tokenizer and weights do not match)");
  model_->eval();
  for (auto& p : model_->parameters()) p.set_requires_grad(false);
}

std::unique_ptr<ClipTextEncoder> ClipTextEncoder::load(const std::string& weights, const std::string& tokenizer,
                                                       torch::Device device) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool is_dir = fs::is_directory(weights, ec);
  const std::string weights_file = is_dir ? (fs::path(weights) / "model.safetensors").string() : weights;
  const std::string tokenizer_path = !tokenizer.empty() ? tokenizer
                                     : is_dir           ? weights
                                                        : fs::path(weights).parent_path().string();
  ClipTokenizer tok = ClipTokenizer::load(tokenizer_path.empty() ? "." : tokenizer_path);
  ClipTextModel model = load_clip_text_model(weights_file);
  model->to(device);
  return std::make_unique<ClipTextEncoder>(std::move(tok), std::move(model));
}

torch::Tensor ClipTextEncoder::encode(const std::vector<std::string>& texts) {
  check_input(!texts.empty(), "", "no prompts to encode");
  for (const auto& t : texts)
    check_input(!ClipTokenizer::clean(t).empty(), "", "empty prompt '" + t + "': a prompt needs at least one word");
  torch::NoGradGuard no_grad;
  const torch::Device device = model_->parameters().front().device();
  const int context = int(std::min<int64_t>(ClipTokenizer::kContextLength, model_->config().context_length));
  return model_->forward(tokenizer_.tokenize_batch(texts, context).to(device));
}

}  // namespace pcmdm
