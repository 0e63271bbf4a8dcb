#include "text/safetensors_torch.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace pcmdm {
namespace {

TEST(SafeTensorsTorch, TensorsRoundTripInEveryDtype) {
  const torch::Tensor base = torch::tensor({{1.5, -2.0, 3.0}, {0.25, 7.0, -8.0}});
  for (auto dtype : {torch::kFloat, torch::kDouble, torch::kHalf, torch::kBFloat16, torch::kLong, torch::kInt,
                     torch::kShort, torch::kChar, torch::kBool}) {
    const torch::Tensor t = base.to(dtype);
    const SafeTensor s = from_tensor(t);
    EXPECT_EQ(s.shape, (std::vector<int64_t>{2, 3}));
    const torch::Tensor back = to_tensor(s, "t");
    EXPECT_EQ(back.scalar_type(), dtype);
    EXPECT_TRUE(back.equal(t)) << s.dtype;
  }
  EXPECT_EQ(from_tensor(torch::zeros({1}, torch::kHalf)).dtype, "F16");
  EXPECT_EQ(from_tensor(torch::zeros({1}, torch::kBFloat16)).dtype, "BF16");
  // F16 bytes decode to the same numbers as the plain-C++ converter gives.
  EXPECT_EQ(from_tensor(base.to(torch::kHalf)).as_float(), (std::vector<float>{1.5f, -2, 3, 0.25f, 7, -8}));
}

TEST(SafeTensorsTorch, NonContiguousTensorsAreStoredInCOrder) {
  const torch::Tensor t = torch::arange(6, torch::kFloat).view({2, 3}).t();  // [[0,3],[1,4],[2,5]]
  const SafeTensor s = from_tensor(t);
  EXPECT_EQ(s.shape, (std::vector<int64_t>{3, 2}));
  EXPECT_EQ(s.as_float(), (std::vector<float>{0, 3, 1, 4, 2, 5}));
}

TEST(SafeTensorsTorch, ModuleStateLoadsIntoAFreshModule) {
  torch::manual_seed(1);
  torch::nn::Sequential a(torch::nn::Linear(3, 4), torch::nn::LayerNorm(torch::nn::LayerNormOptions({4})));
  torch::manual_seed(2);
  torch::nn::Sequential b(torch::nn::Linear(3, 4), torch::nn::LayerNorm(torch::nn::LayerNormOptions({4})));
  const SafeTensorsFile state = module_state(*a, "net.");
  EXPECT_TRUE(state.has("net.0.weight"));
  EXPECT_TRUE(state.has("net.1.bias"));
  load_module_state(*b, state, "ckpt", "net.");
  const torch::Tensor x = torch::randn({2, 3});
  EXPECT_TRUE(a->forward(x).equal(b->forward(x)));
}

TEST(SafeTensorsTorch, MissingMisShapedAndUnexpectedTensorsAreRefused) {
  torch::nn::Linear lin(3, 4);
  SafeTensorsFile state = module_state(*lin);
  auto message = [&](const SafeTensorsFile& f, bool strict) {
    try {
      load_module_state(*lin, f, "ckpt.safetensors", "", strict);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  SafeTensorsFile f = state;
  f.tensors.erase("bias");
  EXPECT_EQ(message(f, true), "ckpt.safetensors: missing tensor 'bias'");
  f = state;
  f.tensors["weight"] = from_tensor(torch::zeros({3, 4}));
  EXPECT_EQ(message(f, true), "ckpt.safetensors: tensor 'weight' has shape [3, 4], the model expects [4, 3]");
  f = state;
  f.tensors["extra"] = from_tensor(torch::zeros({1}));
  EXPECT_EQ(message(f, true), "ckpt.safetensors: unexpected tensor 'extra' (not part of the model)");
  EXPECT_EQ(message(f, false), "accepted");
}

}  // namespace
}  // namespace pcmdm
