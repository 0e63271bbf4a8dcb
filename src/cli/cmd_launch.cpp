// pcmdm launch: runs --nproc copies of a pcmdm command (normally `train`) on this machine as ranks
// of one data-parallel group, each with RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR and MASTER_PORT
// set as torchrun sets them (docs/TRAINING.md, "Data-parallel training"). Several machines: one
// launch per machine with --nnodes, --node-rank and rank 0's --master-addr.
// The ranks run in a process group of their own: Ctrl-C reaches the launcher, which passes each
// signal on once to every rank (the first makes them save and stop together, a second exits at
// once). When a rank fails the others stop on their own (their collectives fail), and any still
// running after --grace seconds are killed; the launcher exits with the first failure's code.
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli/command.h"
#include "train/distributed.h"
#include "util/error.h"

extern char** environ;

namespace pcmdm::cli {
namespace {

struct LaunchArgs {
  int nproc = 0, nnodes = 1, node_rank = 0, master_port = 0;
  std::string master_addr = "127.0.0.1";
  double grace = 30;
  std::vector<std::string> command;
};

std::atomic<int> signals_received{0};
std::atomic<int> last_signal{SIGINT};
void on_signal(int sig) {
  last_signal = sig;
  signals_received.fetch_add(1);
}

std::string self_path() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) fail_internal("pcmdm launch: cannot find its own binary (/proc/self/exe)");
  return std::string(buf.data(), size_t(n));
}

// This process's environment without the variables a rank gets from the launcher.
std::vector<std::string> inherited_environment(const std::vector<std::string>& replaced) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    if (std::find(replaced.begin(), replaced.end(), name) == replaced.end()) env.push_back(entry);
  }
  return env;
}

void validate(const LaunchArgs& a) {
  check_input(a.nproc >= 1 && a.nproc <= 1024, "--nproc", "must be in 1..1024, not " + std::to_string(a.nproc));
  check_input(a.nnodes >= 1, "--nnodes", "must be at least 1, not " + std::to_string(a.nnodes));
  check_input(a.node_rank >= 0 && a.node_rank < a.nnodes, "--node-rank",
              std::to_string(a.node_rank) + " is outside 0.." + std::to_string(a.nnodes - 1));
  check_input(a.master_port == 0 || (a.master_port >= 1 && a.master_port <= 65535), "--master-port",
              std::to_string(a.master_port) + " is outside 1..65535");
  check_input(a.grace >= 0, "--grace", "must not be negative");
  check_input(!a.command.empty(), "pcmdm launch",
              "no command to run; give it after --, e.g. pcmdm launch --nproc 2 -- train --data d.pcd --out runs/x");
  for (const std::string& arg : a.command)
    for (const char* owned : {"--rank", "--world-size", "--master-addr", "--master-port"})
      check_input(arg != owned && arg.rfind(std::string(owned) + "=", 0) != 0, "pcmdm launch",
                  std::string("the launcher sets ") + owned + " for every rank; drop it from the command");
}

struct Rank {
  int rank = 0;
  pid_t pid = -1;
  bool running = false;
};

void run_launch(const LaunchArgs& a) {
  validate(a);
  const int world = a.nproc * a.nnodes;
  const int port = a.master_port > 0 ? a.master_port : (a.nnodes == 1 ? free_loopback_port() : 29500);
  const std::string exe = self_path();
  std::vector<std::string> env_base =
      inherited_environment({"RANK", "WORLD_SIZE", "LOCAL_RANK", "LOCAL_WORLD_SIZE", "MASTER_ADDR", "MASTER_PORT"});
  // Share this machine's cores: PCMDM_THREADS (train/cpu_threads.h) unless the user set it.
  if (std::getenv("PCMDM_THREADS") == nullptr) {
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    env_base.push_back("PCMDM_THREADS=" + std::to_string(std::max(1, cores / a.nproc)));
  }
  std::fprintf(stderr, "pcmdm launch: %d ranks here (%d..%d of %d), rendezvous %s:%d\n", a.nproc, a.node_rank * a.nproc,
               a.node_rank * a.nproc + a.nproc - 1, world, a.master_addr.c_str(), port);

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  const pid_t parent = getpid();
  pid_t group = 0;
  std::vector<Rank> ranks;
  for (int local = 0; local < a.nproc; ++local) {
    const int rank = a.node_rank * a.nproc + local;
    std::vector<std::string> env = env_base;
    env.push_back("RANK=" + std::to_string(rank));
    env.push_back("WORLD_SIZE=" + std::to_string(world));
    env.push_back("LOCAL_RANK=" + std::to_string(local));
    env.push_back("LOCAL_WORLD_SIZE=" + std::to_string(a.nproc));
    env.push_back("MASTER_ADDR=" + a.master_addr);
    env.push_back("MASTER_PORT=" + std::to_string(port));
    std::vector<std::string> args{exe};
    args.insert(args.end(), a.command.begin(), a.command.end());
    std::vector<char*> argv, envp;  // built before fork: the child may only exec
    for (auto& s : args) argv.push_back(s.data());
    for (auto& s : env) envp.push_back(s.data());
    argv.push_back(nullptr);
    envp.push_back(nullptr);

    const pid_t pid = fork();
    if (pid < 0) fail_internal(std::string("pcmdm launch: fork: ") + std::strerror(errno));
    if (pid == 0) {
      setpgid(0, group);
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed launcher still stops its ranks
      if (getppid() != parent) _exit(1);
      signal(SIGINT, SIG_DFL);
      signal(SIGTERM, SIG_DFL);
      execve(exe.c_str(), argv.data(), envp.data());
      _exit(127);
    }
    setpgid(pid, group);  // also here: whichever of the two runs first
    if (group == 0) group = pid;
    ranks.push_back({rank, pid, true});
  }

  using clock = std::chrono::steady_clock;
  int forwarded = 0, exit_code = 0;
  bool failed = false, killed = false;
  clock::time_point kill_at{};
  auto running = [&] { return std::count_if(ranks.begin(), ranks.end(), [](const Rank& r) { return r.running; }); };
  while (running() > 0) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      auto it = std::find_if(ranks.begin(), ranks.end(), [&](const Rank& r) { return r.pid == pid; });
      if (it == ranks.end()) continue;
      it->running = false;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (code != 0 && !failed) {
        failed = true;
        exit_code = code;
        kill_at = clock::now() + std::chrono::milliseconds(int64_t(a.grace * 1000));
        if (running() > 0 && forwarded == 0)  // not after a Ctrl-C: then all stop with 130
          std::fprintf(stderr, "pcmdm launch: rank %d (pid %d) %s %d; the other ranks stop (killed after %g s)\n",
                       it->rank, int(pid), WIFEXITED(status) ? "exited with code" : "was killed by signal",
                       WIFEXITED(status) ? code : WTERMSIG(status), a.grace);
      }
      continue;
    }
    if (pid < 0 && errno != EINTR) break;
    for (; forwarded < signals_received.load(); ++forwarded) kill(-group, last_signal == SIGTERM ? SIGTERM : SIGINT);
    if (failed && !killed && clock::now() >= kill_at) {
      kill(-group, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (exit_code != 0) std::exit(exit_code);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<LaunchArgs>();
  auto* sub = app.add_subcommand(
      "launch", "Run a command (train) as N data-parallel ranks on this machine: pcmdm launch --nproc 2 -- train ...");
  sub->add_option("--nproc", a->nproc, "Ranks (processes) on this machine")->required();
  sub->add_option("--nnodes", a->nnodes, "Machines in the group (one launch on each)")->capture_default_str();
  sub->add_option("--node-rank", a->node_rank, "This machine's index, 0..nnodes-1 (0 runs rank 0)")
      ->capture_default_str();
  sub->add_option("--master-addr", a->master_addr, "Address of the machine with node rank 0, reachable by all")
      ->capture_default_str();
  sub->add_option("--master-port", a->master_port,
                  "Rendezvous port (default: a free one on one machine, 29500 on several)");
  sub->add_option("--grace", a->grace, "Seconds the other ranks get to stop after one fails, then killed")
      ->capture_default_str();
  sub->add_option("command", a->command, "The pcmdm command each rank runs, after --")->expected(-1);
  sub->callback([a] { run_launch(*a); });
}

PCMDM_REGISTER_COMMAND(setup, 25);

}  // namespace
}  // namespace pcmdm::cli
