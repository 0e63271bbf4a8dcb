#include "text/safetensors_torch.h"

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>

#include "util/error.h"

namespace pcmdm {
namespace {

const std::map<std::string, torch::Dtype>& dtype_table() {
  static const std::map<std::string, torch::Dtype> table = {
      {"F32", torch::kFloat}, {"F64", torch::kDouble}, {"F16", torch::kHalf},  {"BF16", torch::kBFloat16},
      {"I64", torch::kLong},  {"I32", torch::kInt},    {"I16", torch::kShort}, {"I8", torch::kChar},
      {"U8", torch::kByte},   {"BOOL", torch::kBool}};
  return table;
}

std::string shape_text(c10::IntArrayRef shape) {
  std::ostringstream s;
  s << "[";
  for (size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  s << "]";
  return s.str();
}

// Parameters first, then buffers, by their dotted names.
std::vector<std::pair<std::string, torch::Tensor>> named_state(const torch::nn::Module& module) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& p : module.named_parameters(true)) out.emplace_back(p.key(), p.value());
  for (const auto& b : module.named_buffers(true)) out.emplace_back(b.key(), b.value());
  return out;
}

}  // namespace

torch::Tensor to_tensor(const SafeTensor& t, const std::string& where) {
  auto it = dtype_table().find(t.dtype);
  if (it == dtype_table().end()) fail_input(where, "dtype " + t.dtype + " is not supported by LibTorch here");
  const int64_t item = safetensors_dtype_size(t.dtype, where);
  check_input(t.numel() >= 0 && int64_t(t.data.size()) == t.numel() * item, where,
              "byte size does not match shape " + shape_text(t.shape));
  torch::Tensor out = torch::empty(t.shape, torch::TensorOptions().dtype(it->second));
  if (!t.data.empty()) std::memcpy(out.data_ptr(), t.data.data(), t.data.size());
  return out;
}

SafeTensor from_tensor(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kCPU).contiguous();
  SafeTensor out;
  for (const auto& [name, dtype] : dtype_table())
    if (dtype == c.scalar_type()) out.dtype = name;
  if (out.dtype.empty())
    fail_internal(std::string("from_tensor: no safetensors dtype for ") + std::string(c10::toString(c.scalar_type())));
  out.shape.assign(c.sizes().begin(), c.sizes().end());
  out.data.resize(size_t(c.numel() * c.element_size()));
  if (!out.data.empty()) std::memcpy(out.data.data(), c.data_ptr(), out.data.size());
  return out;
}

SafeTensorsFile module_state(const torch::nn::Module& module, const std::string& prefix) {
  SafeTensorsFile out;
  for (const auto& [name, tensor] : named_state(module)) out.tensors[prefix + name] = from_tensor(tensor);
  return out;
}

void load_module_state(torch::nn::Module& module, const SafeTensorsFile& file, const std::string& where,
                       const std::string& prefix, bool strict, const std::vector<std::string>& may_be_absent) {
  torch::NoGradGuard no_grad;
  std::set<std::string> expected;
  for (auto& [name, target] : named_state(module)) {
    const std::string key = prefix + name;
    expected.insert(key);
    const bool optional = std::any_of(may_be_absent.begin(), may_be_absent.end(),
                                      [&](const std::string& p) { return name.rfind(p, 0) == 0; });
    if (optional && !file.has(key)) continue;
    const SafeTensor& stored = file.at(key, where);
    const std::vector<int64_t> want(target.sizes().begin(), target.sizes().end());
    check_input(
        stored.shape == want, where,
        "tensor '" + key + "' has shape " + shape_text(stored.shape) + ", the model expects " + shape_text(want));
    target.copy_(to_tensor(stored, where + ": tensor '" + key + "'"));
  }
  if (!strict) return;
  for (const auto& [key, t] : file.tensors)
    if (key.rfind(prefix, 0) == 0 && !expected.count(key))
      fail_input(where, "unexpected tensor '" + key + "' (not part of the model)");
}

}  // namespace pcmdm
