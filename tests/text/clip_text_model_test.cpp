#include "text/clip_text_model.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>

#include "test_support.h"
#include "text/clip_text_encoder.h"
#include "text/safetensors_torch.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// A small tower in the Hugging Face layout: the real vocabulary and context, small width.
constexpr int64_t kVocab = 49408, kContext = 77, kWidth = 64, kLayers = 2, kHeads = 4, kMlp = 256, kProj = 32;

// Random weights under the names of transformers' modeling_clip.py (CLIPModel), written by name
// here rather than from our module, so the test pins the layout down.
SafeTensorsFile random_checkpoint() {
  torch::manual_seed(11);
  SafeTensorsFile f;
  auto put = [&](const std::string& name, std::vector<int64_t> shape, double scale, double offset = 0.0) {
    f.tensors[name] = from_tensor(torch::randn(shape) * scale + offset);
  };
  put("text_model.embeddings.token_embedding.weight", {kVocab, kWidth}, 0.5);
  put("text_model.embeddings.position_embedding.weight", {kContext, kWidth}, 0.5);
  for (int64_t i = 0; i < kLayers; ++i) {
    const std::string p = "text_model.encoder.layers." + std::to_string(i) + ".";
    for (const char* proj : {"q_proj", "k_proj", "v_proj", "out_proj"}) {
      put(p + "self_attn." + proj + ".weight", {kWidth, kWidth}, 0.2);
      put(p + "self_attn." + proj + ".bias", {kWidth}, 0.1);
    }
    put(p + "layer_norm1.weight", {kWidth}, 0.1, 1.0);
    put(p + "layer_norm1.bias", {kWidth}, 0.1);
    put(p + "layer_norm2.weight", {kWidth}, 0.1, 1.0);
    put(p + "layer_norm2.bias", {kWidth}, 0.1);
    put(p + "mlp.fc1.weight", {kMlp, kWidth}, 0.15);
    put(p + "mlp.fc1.bias", {kMlp}, 0.1);
    put(p + "mlp.fc2.weight", {kWidth, kMlp}, 0.1);
    put(p + "mlp.fc2.bias", {kWidth}, 0.1);
  }
  put("text_model.final_layer_norm.weight", {kWidth}, 0.1, 1.0);
  put("text_model.final_layer_norm.bias", {kWidth}, 0.1);
  put("text_projection.weight", {kProj, kWidth}, 0.2);
  // Also in real files, and to be ignored: the vision tower and old persistent buffers.
  put("vision_model.embeddings.class_embedding", {8}, 1.0);
  put("visual_projection.weight", {4, 8}, 1.0);
  f.tensors["text_model.embeddings.position_ids"] = from_tensor(torch::arange(kContext).unsqueeze(0));
  return f;
}

// The checkpoint is written once for the suite (13 MB: the real vocabulary x width 64).
class ClipTower : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = testing::make_temp_dir("clip-tower");
    weights_ = random_checkpoint();
    write_safetensors(dir_ + "/model.safetensors", weights_);
    write_file_atomic(dir_ + "/config.json",
                      R"({"text_config": {"num_attention_heads": 4, "hidden_act": "quick_gelu"}})");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static torch::Tensor w(const std::string& name) {
    return to_tensor(weights_.at(name, "test"), "test").to(torch::kDouble);
  }
  static torch::Tensor ids(std::vector<int64_t> row) {
    row.resize(size_t(kContext), 0);
    return torch::tensor(row, torch::kLong).unsqueeze(0);
  }
  static std::string dir_;
  static SafeTensorsFile weights_;
};
std::string ClipTower::dir_;
SafeTensorsFile ClipTower::weights_;

// Straightforward re-implementation in float64 with plain tensor ops, one head at a time.
torch::Tensor layer_norm(const torch::Tensor& x, const torch::Tensor& g, const torch::Tensor& b) {
  torch::Tensor mean = x.mean(-1, true);
  torch::Tensor var = (x - mean).pow(2).mean(-1, true);
  return (x - mean) / torch::sqrt(var + 1e-5) * g + b;
}

TEST_F(ClipTower, ReadsSizesFromTheWeightsAndHeadsFromConfigJson) {
  ClipTextModel m = load_clip_text_model(dir_ + "/model.safetensors");
  const ClipTextConfig& c = m->config();
  EXPECT_EQ(c.vocab_size, kVocab);
  EXPECT_EQ(c.context_length, kContext);
  EXPECT_EQ(c.width, kWidth);
  EXPECT_EQ(c.num_layers, kLayers);
  EXPECT_EQ(c.num_heads, kHeads);
  EXPECT_EQ(c.mlp_dim, kMlp);
  EXPECT_EQ(c.projection_dim, kProj);
  EXPECT_TRUE(c.quick_gelu);
}

TEST_F(ClipTower, OutputMatchesAnIndependentReimplementation) {
  ClipTextModel m = load_clip_text_model(dir_ + "/model.safetensors");
  const std::vector<int64_t> prompt = {49406, 320, 1125, 539, 320, 2368, 49407};
  torch::NoGradGuard no_grad;
  const torch::Tensor got = m->forward(ids(prompt));
  ASSERT_EQ(got.sizes(), (std::vector<int64_t>{1, kProj}));

  const int64_t L = kContext, d = kWidth / kHeads;
  torch::Tensor x = w("text_model.embeddings.token_embedding.weight").index_select(0, ids(prompt)[0]) +
                    w("text_model.embeddings.position_embedding.weight");
  for (int64_t i = 0; i < kLayers; ++i) {
    const std::string p = "text_model.encoder.layers." + std::to_string(i) + ".";
    auto linear = [&](const torch::Tensor& in, const std::string& name) {
      return torch::matmul(in, w(p + name + ".weight").t()) + w(p + name + ".bias");
    };
    torch::Tensor h = layer_norm(x, w(p + "layer_norm1.weight"), w(p + "layer_norm1.bias"));
    torch::Tensor q = linear(h, "self_attn.q_proj"), k = linear(h, "self_attn.k_proj"),
                  v = linear(h, "self_attn.v_proj");
    std::vector<torch::Tensor> heads;
    for (int64_t head = 0; head < kHeads; ++head) {
      torch::Tensor qh = q.slice(1, head * d, (head + 1) * d), kh = k.slice(1, head * d, (head + 1) * d);
      torch::Tensor scores = torch::matmul(qh, kh.t()) / std::sqrt(double(d));
      torch::Tensor allowed = torch::ones({L, L}, torch::kBool).tril();  // token i sees tokens j <= i
      torch::Tensor e = torch::exp(scores - std::get<0>(scores.max(1, true))) * allowed;
      heads.push_back(torch::matmul(e / e.sum(1, true), v.slice(1, head * d, (head + 1) * d)));
    }
    x = x + linear(torch::cat(heads, 1), "self_attn.out_proj");
    h = linear(layer_norm(x, w(p + "layer_norm2.weight"), w(p + "layer_norm2.bias")), "mlp.fc1");
    x = x + linear(h * torch::sigmoid(1.702 * h), "mlp.fc2");
  }
  x = layer_norm(x, w("text_model.final_layer_norm.weight"), w("text_model.final_layer_norm.bias"));
  const torch::Tensor expected = torch::matmul(x[6], w("text_projection.weight").t());  // EOT at 6

  EXPECT_TRUE(torch::allclose(got[0].to(torch::kDouble), expected, 1e-4, 1e-4))
      << "max diff " << (got[0].to(torch::kDouble) - expected).abs().max().item<double>();
}

TEST_F(ClipTower, EmbeddingIsTakenAtTheEndOfTextToken) {
  ClipTextModel m = load_clip_text_model(dir_ + "/model.safetensors");
  torch::NoGradGuard no_grad;
  const torch::Tensor base = m->forward(ids({49406, 320, 2368, 49407}));
  const torch::Tensor after_eot = m->forward(ids({49406, 320, 2368, 49407, 1125, 539}));
  const torch::Tensor before_eot = m->forward(ids({49406, 320, 1125, 49407}));
  EXPECT_TRUE(torch::allclose(base, after_eot, 1e-6, 1e-6));
  EXPECT_GT((base - before_eot).abs().max().item<float>(), 1e-3);
  // Per-row EOT positions in one batch give each row's own embedding.
  const torch::Tensor both = m->forward(torch::cat({ids({49406, 320, 2368, 49407}), ids({49406, 49407})}));
  EXPECT_TRUE(torch::allclose(both[0], base[0], 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(both[1], m->forward(ids({49406, 49407}))[0], 1e-5, 1e-5));
}

TEST_F(ClipTower, CausalMaskHidesLaterTokens) {
  ClipTextModel m = load_clip_text_model(dir_ + "/model.safetensors");
  torch::NoGradGuard no_grad;
  const torch::Tensor a = m->hidden_states(ids({49406, 320, 1125, 539, 320, 2368, 49407}));
  const torch::Tensor b = m->hidden_states(ids({49406, 320, 1125, 539, 9999, 2368, 49407}));
  EXPECT_TRUE(torch::allclose(a.slice(1, 0, 4), b.slice(1, 0, 4), 1e-6, 1e-6));
  for (int64_t i = 4; i < 7; ++i) EXPECT_GT((a[0][i] - b[0][i]).abs().max().item<float>(), 1e-3) << i;
}

TEST_F(ClipTower, MissingOrMisShapedTensorsAreNamed) {
  const std::string path = dir_ + "/broken.safetensors";
  SafeTensorsFile f = weights_;
  f.tensors.erase("text_model.encoder.layers.1.mlp.fc2.bias");
  write_safetensors(path, f);
  try {
    load_clip_text_model(path, 4);
    ADD_FAILURE() << "missing tensor accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": missing tensor 'text_model.encoder.layers.1.mlp.fc2.bias'");
  }
  f = weights_;
  f.tensors["text_model.encoder.layers.1.self_attn.k_proj.weight"] = from_tensor(torch::zeros({kWidth, kWidth + 1}));
  write_safetensors(path, f);
  try {
    load_clip_text_model(path, 4);
    ADD_FAILURE() << "mis-shaped tensor accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path +
                                         ": tensor 'text_model.encoder.layers.1.self_attn.k_proj.weight' "
                                         "has shape [64, 65], the model expects [64, 64]");
  }
  f = weights_;
  f.tensors.erase("text_projection.weight");
  write_safetensors(path, f);
  EXPECT_THROW(load_clip_text_model(path, 4), Error);
}

TEST_F(ClipTower, FrozenEncoderEmbedsPromptsThroughTheTokenizer) {
  // A tokenizer that knows "cat": a hand-made Hugging Face pair with CLIP's special ids.
  write_file_atomic(dir_ + "/vocab.json",
                    R"({"c":0,"a":1,"t</w>":2,"ca":3,"cat</w>":2368,"<|startoftext|>":49406,"<|endoftext|>":49407})");
  write_file_atomic(dir_ + "/merges.txt", "#version: 0.2\nc a\nca t</w>\n");
  std::unique_ptr<ClipTextEncoder> enc = ClipTextEncoder::load(dir_);
  EXPECT_EQ(enc->dim(), kProj);
  const torch::Tensor e = enc->encode({"Cat", "cat cat"});
  EXPECT_EQ(e.sizes(), (std::vector<int64_t>{2, kProj}));
  EXPECT_FALSE(e.requires_grad());
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::allclose(e[0], enc->model()->forward(ids({49406, 2368, 49407}))[0], 1e-6, 1e-6));
  try {
    enc->encode({"cat", "  "});
    ADD_FAILURE() << "empty prompt accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("empty prompt"), std::string::npos);
  }
}

TEST_F(ClipTower, TokenizerThatDoesNotFitTheWeightsIsRefused) {
  const std::string tok_dir = testing::make_temp_dir("clip-bigvocab");
  write_file_atomic(tok_dir + "/vocab.json", R"({"c":0,"c</w>":1,"<|startoftext|>":60000,"<|endoftext|>":60001})");
  write_file_atomic(tok_dir + "/merges.txt", "#version: 0.2\nc c</w>\n");
  try {
    ClipTextEncoder::load(dir_ + "/model.safetensors", tok_dir);
    ADD_FAILURE() << "mismatched tokenizer accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tokenizer ids reach 60001 but the model's token embedding has 49408 rows"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(tok_dir);
}

}  // namespace
}  // namespace pcmdm
