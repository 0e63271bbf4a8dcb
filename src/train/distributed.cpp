#include "train/distributed.h"

// Compiled without the torch PCH, with USE_C10D_GLOO / USE_C10D_NCCL set where this LibTorch has
// those process groups (cmake/distributed.cmake); without Gloo's headers only the options remain.
#ifdef PCMDM_WITH_GLOO
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#endif
#ifdef PCMDM_WITH_NCCL
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif
#include <torch/version.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "util/error.h"

namespace pcmdm {
namespace {

int env_int(const char* name, int current) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return current;
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  check_input(end != nullptr && *end == '\0' && v >= INT32_MIN && v <= INT32_MAX,
              std::string("environment variable ") + name, std::string("'") + value + "' is not an integer");
  return int(v);
}

}  // namespace

const char* collective_backend_name(CollectiveBackend b) {
  switch (b) {
    case CollectiveBackend::Auto:
      return "auto";
    case CollectiveBackend::Gloo:
      return "gloo";
    case CollectiveBackend::Nccl:
      return "nccl";
  }
  return "?";
}

CollectiveBackend parse_collective_backend(const std::string& name, const std::string& where) {
  if (name == "auto") return CollectiveBackend::Auto;
  if (name == "gloo") return CollectiveBackend::Gloo;
  if (name == "nccl") return CollectiveBackend::Nccl;
  fail_input(where, "unknown backend '" + name + "' (expected auto, gloo or nccl)");
}

void DistributedOptions::validate(const std::string& where) const {
  check_input(world_size >= 1, where, "the world size must be at least 1, not " + std::to_string(world_size));
  check_input(rank >= 0 && rank < world_size, where,
              "rank " + std::to_string(rank) + " is outside 0.." + std::to_string(world_size - 1) + " (world size " +
                  std::to_string(world_size) + ")");
  check_input(!master_addr.empty(), where, "the master address is empty");
  check_input(master_port >= 1 && master_port <= 65535, where,
              "master port " + std::to_string(master_port) + " is outside 1..65535");
  check_input(timeout_seconds > 0 && timeout_seconds <= 86400, where,
              "the timeout must be in (0, 86400] seconds, not " + std::to_string(timeout_seconds));
}

DistributedOptions apply_distributed_environment(DistributedOptions o) {
  o.rank = env_int("RANK", o.rank);
  o.world_size = env_int("WORLD_SIZE", o.world_size);
  if (const char* addr = std::getenv("MASTER_ADDR"); addr != nullptr && *addr != '\0') o.master_addr = addr;
  o.master_port = env_int("MASTER_PORT", o.master_port);
  return o;
}

int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) fail_internal(std::string("socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    close(fd);
    fail_internal(std::string("no free loopback port: ") + std::strerror(errno));
  }
  close(fd);
  return ntohs(addr.sin_port);
}

bool nccl_compiled() {
#ifdef PCMDM_WITH_NCCL
  return true;
#else
  return false;
#endif
}

#ifdef PCMDM_WITH_GLOO
namespace {

// The common base of the process groups: ProcessGroup in LibTorch 1.x, Backend from 2.0 on.
#if TORCH_VERSION_MAJOR >= 2
using Collectives = c10d::Backend;
#else
using Collectives = c10d::ProcessGroup;
#endif

std::chrono::milliseconds millis(double seconds) { return std::chrono::milliseconds(int64_t(seconds * 1000.0)); }

std::string message_of(const std::exception& e) {
  if (const auto* c10 = dynamic_cast<const c10::Error*>(&e)) return c10->what_without_backtrace();
  return e.what();
}

bool is_loopback(const std::string& host) { return host == "localhost" || host.rfind("127.", 0) == 0 || host == "::1"; }

}  // namespace

struct DataParallelGroup::Impl {
  DistributedOptions options;
  CollectiveBackend backend = CollectiveBackend::Gloo;
  torch::Device comm_device = torch::kCPU;  // where the process group wants its tensors
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<Collectives> group;

  std::string describe() const {
    return "rank " + std::to_string(options.rank) + " of " + std::to_string(options.world_size) + " (" +
           collective_backend_name(backend) + ", " + options.master_addr + ":" + std::to_string(options.master_port) +
           ")";
  }

  // Runs a collective; an error (a closed connection, a timeout) becomes one clear line.
  template <class F>
  auto guarded(const std::string& what, F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const Error&) {
      throw;  // already says what happened
    } catch (const std::exception& e) {
      fail_internal("data-parallel training, " + describe() + ": " + what + " failed: " + message_of(e) +
                    " (another rank stopped, died or cannot be reached; see its output)");
    }
  }

  void wait_all(std::vector<c10::intrusive_ptr<c10d::Work>>& works, const std::string& what) {
    guarded(what, [&] {
      for (auto& w : works) w->wait();
      return 0;
    });
  }
};

DataParallelGroup::DataParallelGroup(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DataParallelGroup::~DataParallelGroup() = default;

std::unique_ptr<DataParallelGroup> DataParallelGroup::connect(const DistributedOptions& options, torch::Device device) {
  options.validate("data-parallel training");
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  CollectiveBackend backend = options.backend;
  if (backend == CollectiveBackend::Auto)
    backend = device.is_cuda() && nccl_compiled() ? CollectiveBackend::Nccl : CollectiveBackend::Gloo;
  check_input(backend != CollectiveBackend::Nccl || nccl_compiled(), "--dist-backend nccl",
              "this build of pcmdm has no NCCL process group (it needs a CUDA LibTorch with c10d NCCL); "
              "use gloo");
  check_input(backend != CollectiveBackend::Nccl || device.is_cuda(), "--dist-backend nccl",
              "NCCL needs --device cuda");
  impl->backend = backend;
  impl->comm_device = backend == CollectiveBackend::Nccl ? device : torch::Device(torch::kCPU);
  const std::string where = impl->describe();
  const auto timeout = millis(options.timeout_seconds);

  c10d::TCPStoreOptions store_options;
  store_options.port = uint16_t(options.master_port);
  store_options.isServer = options.rank == 0;
  store_options.numWorkers = size_t(options.world_size);
  store_options.waitWorkers = false;  // its wait gives up silently; the count below says who is missing
  store_options.timeout = timeout;
  const std::string timeout_text = std::to_string(int64_t(std::ceil(options.timeout_seconds))) + " s";
  try {
    impl->store = c10::make_intrusive<c10d::TCPStore>(options.master_addr, store_options);
  } catch (const std::exception& e) {
    fail_internal("data-parallel training, " + where + ": " +
                  (options.rank == 0 ? "cannot serve the rendezvous store (is the port taken?): "
                                     : "cannot reach rank 0's store within " + timeout_text +
                                           " (is rank 0 running there, is the port open?): ") +
                  message_of(e));
  }
  impl->guarded("the rendezvous", [&] {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int64_t joined = impl->store->add("pcmdm/joined", 1);
    while (joined < options.world_size) {
      if (std::chrono::steady_clock::now() > deadline)
        fail_internal("data-parallel training, " + where + ": rendezvous: only " + std::to_string(joined) + " of " +
                      std::to_string(options.world_size) + " ranks joined within " + timeout_text +
                      " (start every rank with the same --world-size and --master-addr/--master-port)");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      joined = impl->store->add("pcmdm/joined", 0);
    }
    return 0;
  });

  impl->group = impl->guarded("joining the process group", [&]() -> c10::intrusive_ptr<Collectives> {
    if (backend == CollectiveBackend::Nccl) {
#ifdef PCMDM_WITH_NCCL
      auto nccl_options = c10d::ProcessGroupNCCL::Options::create();
      nccl_options->timeout = timeout;
      return c10::make_intrusive<c10d::ProcessGroupNCCL>(impl->store, options.rank, options.world_size, nccl_options);
#endif
    }
    auto gloo_options = c10d::ProcessGroupGloo::Options::create(timeout);
    // Which network interface carries the traffic: GLOO_SOCKET_IFNAME as in PyTorch, loopback for
    // one machine, else the address this host's name resolves to.
    if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"); ifname != nullptr && *ifname != '\0')
      gloo_options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(ifname));
    else if (is_loopback(options.master_addr))
      gloo_options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    else
      gloo_options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    return c10::make_intrusive<c10d::ProcessGroupGloo>(impl->store, options.rank, options.world_size, gloo_options);
  });
  return std::unique_ptr<DataParallelGroup>(new DataParallelGroup(std::move(impl)));
}

int DataParallelGroup::rank() const { return impl_->options.rank; }
int DataParallelGroup::world_size() const { return impl_->options.world_size; }
std::string DataParallelGroup::describe() const { return impl_->describe(); }

void DataParallelGroup::average_gradients(const std::vector<torch::Tensor>& params, int64_t bucket_bytes) {
  torch::NoGradGuard no_grad;
  if (params.empty()) return;
  // Buckets of consecutive parameters; each flat buffer ends with one "has a gradient" flag per
  // parameter, so that agreement on which gradients exist costs no extra collective.
  struct Bucket {
    size_t first = 0, count = 0;
    int64_t numel = 0;
    torch::Tensor flat, sent;
  };
  std::vector<Bucket> buckets;
  const int64_t element_bytes = int64_t(params[0].element_size());
  for (size_t i = 0; i < params.size(); ++i) {
    check_input(params[i].scalar_type() == params[0].scalar_type(), "average_gradients", "parameters of mixed dtypes");
    const int64_t n = params[i].numel();
    if (buckets.empty() || (buckets.back().numel + n) * element_bytes > bucket_bytes)
      buckets.push_back({i, 0, 0, {}, {}});
    buckets.back().count += 1;
    buckets.back().numel += n;
  }
  std::vector<c10::intrusive_ptr<c10d::Work>> works;
  for (Bucket& b : buckets) {
    b.flat = torch::zeros({b.numel + int64_t(b.count)}, params[b.first].options());
    int64_t offset = 0;
    for (size_t k = 0; k < b.count; ++k) {
      const torch::Tensor& p = params[b.first + k];
      if (p.grad().defined()) {
        b.flat.slice(0, offset, offset + p.numel()).copy_(p.grad().reshape(-1));
        b.flat[b.numel + int64_t(k)].fill_(1);
      }
      offset += p.numel();
    }
    b.sent = b.flat.device() == impl_->comm_device ? b.flat : b.flat.to(impl_->comm_device);
    std::vector<at::Tensor> one{b.sent};
    works.push_back(impl_->guarded("the gradient all-reduce", [&] { return impl_->group->allreduce(one); }));
  }
  impl_->wait_all(works, "the gradient all-reduce");
  for (Bucket& b : buckets) {
    if (!b.sent.is_same(b.flat)) b.flat.copy_(b.sent);
    b.flat.slice(0, 0, b.numel).div_(double(world_size()));
    const std::vector<float> has_grad = [&] {
      const torch::Tensor flags = b.flat.slice(0, b.numel).to(torch::kCPU, torch::kFloat);
      return std::vector<float>(flags.data_ptr<float>(), flags.data_ptr<float>() + b.count);
    }();
    int64_t offset = 0;
    for (size_t k = 0; k < b.count; ++k) {
      torch::Tensor p = params[b.first + k];
      const torch::Tensor mean = b.flat.slice(0, offset, offset + p.numel()).view_as(p);
      offset += p.numel();
      if (has_grad[k] < 0.5f) continue;  // no rank had one
      if (p.grad().defined())
        p.mutable_grad().copy_(mean);
      else
        p.mutable_grad() = mean.clone();
    }
  }
}

std::vector<double> DataParallelGroup::sum(const std::vector<double>& values) {
  torch::Tensor t = torch::tensor(values, torch::kFloat64).to(impl_->comm_device);
  std::vector<at::Tensor> one{t};
  std::vector<c10::intrusive_ptr<c10d::Work>> works{
      impl_->guarded("the all-reduce of the step's loss", [&] { return impl_->group->allreduce(one); })};
  impl_->wait_all(works, "the all-reduce of the step's loss");
  const torch::Tensor out = t.to(torch::kCPU).contiguous();
  return std::vector<double>(out.data_ptr<double>(), out.data_ptr<double>() + out.numel());
}

void DataParallelGroup::broadcast_from_root(std::vector<torch::Tensor>& tensors) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> sent;
  std::vector<c10::intrusive_ptr<c10d::Work>> works;
  for (torch::Tensor& t : tensors) {  // in place where the group can use the tensor as it is
    const bool direct = t.device() == impl_->comm_device && t.is_contiguous();
    sent.push_back(direct ? t.detach() : t.detach().to(impl_->comm_device).contiguous());
    std::vector<at::Tensor> one{sent.back()};
    works.push_back(impl_->guarded("the broadcast of rank 0's state", [&] { return impl_->group->broadcast(one); }));
  }
  impl_->wait_all(works, "the broadcast of rank 0's state");
  for (size_t i = 0; i < tensors.size(); ++i)
    if (sent[i].data_ptr() != tensors[i].data_ptr()) tensors[i].detach().copy_(sent[i]);
}

std::string DataParallelGroup::share_from_root(const std::string& key, const std::string& value) {
  const std::string full_key = "pcmdm/" + key;
  return impl_->guarded("sharing " + key + " from rank 0", [&] {
    if (is_root()) {
      impl_->store->set(full_key, std::vector<uint8_t>(value.begin(), value.end()));
      return value;
    }
    const std::vector<uint8_t> bytes = impl_->store->get(full_key);
    return std::string(bytes.begin(), bytes.end());
  });
}

void DataParallelGroup::barrier() {
  std::vector<c10::intrusive_ptr<c10d::Work>> works{
      impl_->guarded("the barrier", [&] { return impl_->group->barrier(); })};
  impl_->wait_all(works, "the barrier");
}

#else  // no c10d Gloo in this build: the single-process trainer only

struct DataParallelGroup::Impl {
  DistributedOptions options;
};
DataParallelGroup::DataParallelGroup(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DataParallelGroup::~DataParallelGroup() = default;
std::unique_ptr<DataParallelGroup> DataParallelGroup::connect(const DistributedOptions& options, torch::Device) {
  options.validate("data-parallel training");
  fail_input("--world-size " + std::to_string(options.world_size),
             "this build of pcmdm has no c10d Gloo process group (gloo headers were not found at build "
             "time; install libgloo-dev and rebuild)");
}
int DataParallelGroup::rank() const { return impl_->options.rank; }
int DataParallelGroup::world_size() const { return impl_->options.world_size; }
std::string DataParallelGroup::describe() const { return "no data-parallel support"; }
void DataParallelGroup::average_gradients(const std::vector<torch::Tensor>&, int64_t) {}
std::vector<double> DataParallelGroup::sum(const std::vector<double>& values) { return values; }
void DataParallelGroup::broadcast_from_root(std::vector<torch::Tensor>&) {}
std::string DataParallelGroup::share_from_root(const std::string&, const std::string& value) { return value; }
void DataParallelGroup::barrier() {}

#endif  // PCMDM_WITH_GLOO

}  // namespace pcmdm
