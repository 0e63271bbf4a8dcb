#pragma once
// Data-parallel training on LibTorch's own distributed engine (c10d, docs/TRAINING.md): a
// TCPStore for the rendezvous (rank 0 serves it at MASTER_ADDR:MASTER_PORT), ProcessGroupGloo on
// the CPU, ProcessGroupNCCL for CUDA tensors when this LibTorch has it. The trainer uses a group to
// average gradients, agree on scalars (the loss, a stop request) and copy rank 0's state to all.
// Every collective is bounded by the timeout; a rank that dies or stalls makes the others throw a
// pcmdm::Error naming what was lost, instead of hanging.
#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

namespace pcmdm {

enum class CollectiveBackend { Auto, Gloo, Nccl };
const char* collective_backend_name(CollectiveBackend b);  // "auto", "gloo", "nccl"
CollectiveBackend parse_collective_backend(const std::string& name, const std::string& where);

struct DistributedOptions {
  int rank = 0;
  int world_size = 1;
  std::string master_addr = "127.0.0.1";  // where rank 0 serves the TCPStore
  int master_port = 29500;
  double timeout_seconds = 300;  // rendezvous and every collective
  CollectiveBackend backend = CollectiveBackend::Auto;

  bool distributed() const { return world_size > 1; }
  void validate(const std::string& where) const;  // BadInput naming the bad field
};

// `base` with RANK, WORLD_SIZE, MASTER_ADDR and MASTER_PORT applied where they are set; a
// malformed value is BadInput naming the variable.
DistributedOptions apply_distributed_environment(DistributedOptions base);

// A loopback TCP port that was free a moment ago (a store can bind it right after); Internal error
// when the system gives none.
int free_loopback_port();

// Whether this build has the NCCL process group (a CUDA LibTorch with c10d NCCL).
bool nccl_compiled();

class DataParallelGroup {
 public:
  // Joins the group: rank 0 serves the store and waits (up to the timeout) for all ranks.
  // `device` is where the gradients live; Auto picks NCCL for CUDA when compiled, else Gloo
  // (CUDA tensors then go through host memory).
  static std::unique_ptr<DataParallelGroup> connect(const DistributedOptions& options, torch::Device device);
  ~DataParallelGroup();

  int rank() const;
  int world_size() const;
  bool is_root() const { return rank() == 0; }
  std::string describe() const;  // "rank 1 of 2 (gloo, 127.0.0.1:29500)"

  // Every rank's gradients summed and divided by the world size, in place, in buckets of at most
  // `bucket_bytes` (one all-reduce each, all in flight at once). A parameter with no gradient on
  // any rank keeps none (so AdamW leaves it alone, as in one process); one with a gradient on
  // some ranks gets the average with zeros for the others.
  void average_gradients(const std::vector<torch::Tensor>& params, int64_t bucket_bytes = 25 << 20);
  // Element-wise sums over the ranks (float64).
  std::vector<double> sum(const std::vector<double>& values);
  // Rank 0's values copied into every rank's tensors, in place (same shapes everywhere).
  void broadcast_from_root(std::vector<torch::Tensor>& tensors);
  // Rank 0 publishes `value` under `key`; every rank returns it (the others wait for it).
  std::string share_from_root(const std::string& key, const std::string& value);
  void barrier();

 private:
  struct Impl;
  explicit DataParallelGroup(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pcmdm
