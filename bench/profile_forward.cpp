// Where the denoiser's forward spends its time: runs one compositional step's forward (6 sequences
// of 97 tokens, as in `pcmdm bench`) under LibTorch's CPU profiler and prints, per ATen operator,
// the self time (time inside the operator minus the operators it calls) and the calls per forward.
// This is the "profile before optimising" step of docs/PERFORMANCE.md.
//
//   pcmdm_profile_forward [--latent 256|512] [--reps N] [--time] [--glibc-heap]
// --time: wall time only, no profiler; --glibc-heap: leave glibc's heap options at their defaults
// instead of keeping freed memory as `pcmdm` does (util/heap_policy.h).
#include <torch/csrc/autograd/profiler_legacy.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "model/paper_size_config.h"
#include "cli/cpu_threads.h"
#include "util/heap_policy.h"

namespace {

using torch::autograd::profiler::EventKind;
using torch::autograd::profiler::LegacyEvent;

struct OpTime {
  double self_us = 0, total_us = 0;
  int64_t calls = 0;
};

// Pairs push/pop events per thread; self time = own span minus the spans of direct children.
std::map<std::string, OpTime> aggregate(const torch::autograd::profiler::thread_event_lists& lists) {
  std::map<std::string, OpTime> ops;
  for (const auto& events : lists) {
    struct Open {
      const LegacyEvent* push;
      double children_us;
    };
    std::vector<Open> stack;
    for (const auto& e : events) {
      if (e.kind() == EventKind::PushRange) {
        stack.push_back({&e, 0});
      } else if (e.kind() == EventKind::PopRange && !stack.empty()) {
        const Open open = stack.back();
        stack.pop_back();
        const double span = open.push->cpuElapsedUs(e);
        OpTime& op = ops[open.push->name()];
        op.total_us += span;
        op.self_us += span - open.children_us;
        op.calls += 1;
        if (!stack.empty()) stack.back().children_us += span;
      }
    }
  }
  return ops;
}

}  // namespace

int main(int argc, char** argv) {
  int latent = 256, reps = 20;
  bool time_only = false;
  bool glibc_heap = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--latent") && i + 1 < argc)
      latent = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--time"))
      time_only = true;
    else if (!std::strcmp(argv[i], "--glibc-heap"))
      glibc_heap = true;
    else {
      std::fprintf(stderr, "usage: %s [--latent N] [--reps N] [--time] [--glibc-heap]\n", argv[0]);
      return 2;
    }
  }
  const std::string threads = pcmdm::configure_cpu_threads();
  if (!glibc_heap) pcmdm::keep_freed_heap_memory();
  torch::InferenceMode inference;
  pcmdm::DenoiserConfig c;
  try {
    c = pcmdm::paper_size_config(latent);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: --latent %d: %s\n", argv[0], latent, e.what());
    return 2;
  }
  torch::manual_seed(0);
  pcmdm::Denoiser net(c);
  net->eval();
  const int64_t batch = 6, frames = 90;
  auto x = torch::randn({batch, frames, c.feature_dim});
  auto t = torch::full({batch}, 500, torch::kLong);
  auto text = torch::randn({batch, c.text_dim});
  auto past = torch::randn({batch, c.past_frames, c.feature_dim});
  for (int i = 0; i < 3; ++i) net->forward(x, t, text, past);  // warm-up

  if (time_only) {  // median wall time of single forwards
    std::vector<double> ms;
    for (int i = 0; i < reps; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      net->forward(x, t, text, past);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("denoiser %d/8 forward, %lld x %lld frames, %s, %s: median %.1f ms, min %.1f ms (%d calls)\n", latent,
                (long long)batch, (long long)frames, threads.c_str(), pcmdm::heap_policy_name(), ms[ms.size() / 2],
                ms.front(), reps);
    return 0;
  }
  torch::autograd::profiler::enableProfilerLegacy(
      torch::profiler::impl::ProfilerConfig(torch::profiler::impl::ProfilerState::CPU));
  for (int i = 0; i < reps; ++i) net->forward(x, t, text, past);
  const auto ops = aggregate(torch::autograd::profiler::disableProfilerLegacy());

  std::vector<std::pair<std::string, OpTime>> rows(ops.begin(), ops.end());
  std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.second.self_us > b.second.self_us; });
  double all_self = 0;
  for (auto& [name, op] : rows) all_self += op.self_us;
  std::printf("denoiser %d/8 forward, %lld x %lld frames, %s; per forward (mean of %d):\n\n", latent, (long long)batch,
              (long long)frames, threads.c_str(), reps);
  std::printf("| operator | self ms | share | calls |\n|---|---|---|---|\n");
  for (auto& [name, op] : rows) {
    if (op.self_us / all_self < 0.005) continue;
    std::printf("| %s | %.2f | %.1f%% | %.0f |\n", name.c_str(), op.self_us / reps / 1e3, 100 * op.self_us / all_self,
                double(op.calls) / reps);
  }
  std::printf("| all | %.2f | 100%% | |\n", all_self / reps / 1e3);
  return 0;
}
