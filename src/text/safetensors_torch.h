#pragma once
// Between safetensors (io/safetensors.h, plain C++) and LibTorch: tensors, and whole module states
// stored under their parameter names ("encoder.layers.0.linear1.weight", ...). Used for CLIP
// weights and for the project's own checkpoints.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "io/safetensors.h"

namespace pcmdm {

// A CPU tensor of the matching dtype (F32 -> kFloat, F16 -> kHalf, BF16 -> kBFloat16, F64, I64,
// I32, I16, I8, U8, BOOL). `where` names the input in errors (e.g. "w.safetensors: tensor 'x'").
torch::Tensor to_tensor(const SafeTensor& t, const std::string& where);
// Any device and layout; the bytes are copied (contiguous, C order).
SafeTensor from_tensor(const torch::Tensor& t);

// Parameters and buffers of `module`, each stored as "<prefix><name>".
SafeTensorsFile module_state(const torch::nn::Module& module, const std::string& prefix = "");

// Copies "<prefix><name>" of `file` into every parameter and buffer of `module` (converting the
// dtype, keeping the module's device). Throws BadInput naming `where` for a missing or mis-shaped
// tensor; with `strict`, also for a tensor under `prefix` that the module does not have. Names
// starting with one of `may_be_absent` (module-relative) keep their current values when the file
// lacks them: parts a fine-tuning branch adds to a trained network.
void load_module_state(torch::nn::Module& module, const SafeTensorsFile& file, const std::string& where,
                       const std::string& prefix = "", bool strict = true,
                       const std::vector<std::string>& may_be_absent = {});

}  // namespace pcmdm
