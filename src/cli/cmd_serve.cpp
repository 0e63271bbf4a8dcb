// pcmdm serve: the HTTP API and the web viewer (docs/SERVE.md).
#include <signal.h>
#include <torch/torch.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <thread>

#include "cli/command.h"
#include "cli/device.h"
#include "cli/cpu_threads.h"
#include "sampling/prompt.h"
#include "serve/motion_server.h"
#include "util/error.h"
#include "util/interrupt.h"

namespace pcmdm::cli {
namespace {

struct ServeArgs {
  std::string model, device = "cpu", web_root;
  ServeOptions options;
  double idle_minutes = 30;
  bool quiet = false;
};

void run_serve(ServeArgs a) {
  ServeLimits& l = a.options.limits;
  check_input(l.default_steps >= l.min_steps && l.default_steps <= l.max_steps, "--steps",
              "must be between 1 and --max-steps");
  check_input(a.idle_minutes > 0, "--session-idle-minutes", "must be positive");
  check_input(l.max_queue_wait_seconds > 0, "--queue-wait", "must be positive");
  check_input(
      std::isfinite(l.max_prompt_seconds) && l.max_prompt_seconds > 0 && l.max_prompt_seconds <= kMaxPromptSeconds,
      "--max-prompt-seconds", "must be positive and at most " + std::to_string(int(kMaxPromptSeconds)));
  l.session_idle_seconds = a.idle_minutes * 60;
  signal(SIGPIPE, SIG_IGN);
  install_interrupt_handler();  // first: a Ctrl-C while the model loads still stops cleanly
  configure_cpu_threads();
  MotionModel model = MotionModel::load(a.model, parse_device(a.device));
  a.options.web_root = find_web_root(a.web_root);
  if (!a.quiet) a.options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  MotionServer server(model, a.options);
  const int port = server.bind();
  std::printf("pcmdm serve: http://%s:%d/  (model %s; %s)\n", a.options.host.c_str(), port, a.model.c_str(),
              a.options.web_root.empty() ? "viewer files not found: API only, see --web-root"
                                         : ("viewer from " + a.options.web_root).c_str());
  std::fflush(stdout);
  std::atomic<bool> done{false};
  std::thread watcher([&] {  // Ctrl-C: stop serving, end event streams, return cleanly
    while (!done && !interrupted()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    while (!done && !server.running()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!done) server.stop();  // once listening: a stop() before that would be lost
  });
  server.listen();
  done = true;
  watcher.join();
}

void setup(CLI::App& app) {
  auto a = std::make_shared<ServeArgs>();
  auto* sub = app.add_subcommand("serve", "Serve the HTTP API and the web viewer (streamed prompts, BVH export)");
  sub->add_option("--model", a->model, "Model folder (model.json + model.safetensors) or checkpoint")->required();
  sub->add_option("--port", a->options.port, "TCP port (0 = any free port)")->capture_default_str();
  sub->add_option("--host", a->options.host, "Address to listen on (0.0.0.0 = every interface)")->capture_default_str();
  sub->add_option("--web-root", a->web_root, "Folder of the viewer's built files (default: found next to the binary)");
  sub->add_option("--device", a->device, "cpu or cuda")->capture_default_str();
  auto& l = a->options.limits;
  sub->add_option("--steps", l.default_steps, "Default diffusion steps (respaced) when a request gives none")
      ->capture_default_str();
  sub->add_option("--max-steps", l.max_steps, "Most diffusion steps a request may ask for")->capture_default_str();
  sub->add_option("--max-prompt-seconds", l.max_prompt_seconds,
                  "Longest prompt a request may ask for; prompts longer than the model's trained length are "
                  "generated as several windows of the same text")
      ->capture_default_str();
  sub->add_option("--max-sessions", l.max_sessions, "Most open streaming sessions")->capture_default_str();
  sub->add_option("--max-segments", l.max_segments_per_session, "Most segments per session")->capture_default_str();
  sub->add_option("--session-idle-minutes", a->idle_minutes, "Idle sessions are dropped after this long")
      ->capture_default_str();
  sub->add_option("--jobs", l.max_running_jobs, "Generations running at once")->capture_default_str();
  sub->add_option("--queue", l.max_queued_jobs, "Generations waiting for a turn before requests get 503")
      ->capture_default_str();
  sub->add_option("--queue-wait", l.max_queue_wait_seconds,
                  "Seconds a queued generation waits for its turn before it is answered 503")
      ->capture_default_str();
  sub->add_flag("--quiet", a->quiet, "No request log");
  sub->callback([a] { run_serve(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 70);

}  // namespace pcmdm::cli
