// End to end: the real `pcmdm train` binary as several processes on loopback (pcmdm launch, or
// ranks started by hand with RANK / WORLD_SIZE / MASTER_* as on several machines).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "data/dataset_file.h"
#include "test_support.h"
#include "train/checkpoint.h"
#include "train/distributed.h"
#include "train/loss_log.h"
#include "train_test_data.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kBinary = std::string(PCMDM_BINARY_DIR) + "/pcmdm";

// A tiny data set (clips and pairs, so ranks see different pair counts) and a tiny model.
struct Fixture {
  static constexpr double kLr = 1e-3;
  std::string dir, data, config;
  Fixture() {
    dir = testing::make_temp_dir("dist");
    data = dir + "/synthetic.pcd";
    config = dir + "/tiny.json";
    save_dataset(data, testing::synthetic_dataset(3, 4));
    const RunConfig c = testing::tiny_run_config(0.0);
    const nlohmann::json file = {{"denoiser", c.denoiser.to_json()},
                                 {"text_encoder", c.text_encoder.to_json()},
                                 {"train", {{"lr", kLr}, {"samples", "both"}, {"seed", 3}}}};
    write_file_atomic(config, file.dump(2));
  }
  ~Fixture() { fs::remove_all(dir); }
  std::vector<std::string> train(const std::string& out, int64_t steps) const {
    return {"train",   "--data", data,     "--config", config, "--out", out, "--steps", std::to_string(steps),
            "--batch", "4",      "--quiet"};
  }
};

// Starts the binary with `args` and extra environment entries, stdout and stderr into `log`.
pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env_extra, const std::string& log) {
  std::vector<std::string> all{kBinary};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<std::string> env{"PCMDM_THREADS=1"};
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  env.insert(env.end(), env_extra.begin(), env_extra.end());
  std::vector<char*> argv, envp;
  for (auto& s : all) argv.push_back(s.data());
  for (auto& s : env) envp.push_back(s.data());
  argv.push_back(nullptr);
  envp.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execve(kBinary.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

// The exit code, or -1 (and the process killed) when it runs past `seconds`.
int wait_for(pid_t pid, double seconds) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(int64_t(seconds * 1000));
  while (Clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

int run(const std::vector<std::string>& args, const std::string& log, double seconds = 120) {
  return wait_for(spawn(args, {}, log), seconds);
}

std::string text_of(const std::string& path) { return file_exists(path) ? read_file(path) : ""; }

// The weights (denoiser.*, text.*) of a run's newest checkpoint.
std::map<std::string, std::vector<float>> final_weights(const std::string& run_dir) {
  const std::vector<std::string> checkpoints = list_checkpoints(run_dir);
  EXPECT_FALSE(checkpoints.empty()) << run_dir;
  std::map<std::string, std::vector<float>> w;
  if (checkpoints.empty()) return w;
  for (const auto& [name, t] : read_checkpoint(checkpoints.front()).tensors)
    if (name.rfind("denoiser.", 0) == 0 || name.rfind("text.", 0) == 0) w[name] = t.as_float();
  return w;
}

// Every parameter within 1e-5, and every logged loss. One exception, from the maths rather than
// the code: the key bias of attention (the middle third of in_proj_bias) has an exactly zero
// gradient (softmax ignores a shift shared by all keys), so both runs' gradients there are float
// noise, which AdamW's normalisation turns into steps of up to about lr; they only stay within that.
void expect_same_weights(const std::string& one_dir, const std::string& two_dir, int64_t steps, double lr) {
  const auto a = final_weights(one_dir), b = final_weights(two_dir);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 10u);
  double worst = 0;
  for (const auto& [name, w] : a) {
    ASSERT_EQ(w.size(), b.at(name).size()) << name;
    const bool key_bias = name.size() > 12 && name.compare(name.size() - 12, 12, "in_proj_bias") == 0;
    for (size_t i = 0; i < w.size(); ++i) {
      const double diff = std::fabs(w[i] - b.at(name)[i]);
      if (key_bias && i >= w.size() / 3 && i < 2 * w.size() / 3)
        EXPECT_LE(diff, 2.0 * lr * double(steps)) << name << "[" << i << "]";
      else
        worst = std::max(worst, diff);
    }
  }
  EXPECT_LT(worst, 1e-5) << "largest parameter difference";
  const auto la = read_loss_log(one_dir + "/loss.csv", 1 << 20), lb = read_loss_log(two_dir + "/loss.csv", 1 << 20);
  ASSERT_EQ(la.size(), size_t(steps));
  ASSERT_EQ(lb.size(), size_t(steps));
  for (size_t i = 0; i < la.size(); ++i) EXPECT_NEAR(la[i].loss, lb[i].loss, 1e-5) << "step " << la[i].step;
}

TEST(DistributedTrain, TwoRanksEndWithTheWeightsOfOneProcessOnTheCombinedBatch) {
  const Fixture f;
  const std::string one = f.dir + "/one", two = f.dir + "/two";
  ASSERT_EQ(run(f.train(one, 5), f.dir + "/one.log"), 0) << text_of(f.dir + "/one.log");
  std::vector<std::string> launch{"launch", "--nproc", "2", "--"};
  const std::vector<std::string> train = f.train(two, 5);
  launch.insert(launch.end(), train.begin(), train.end());
  ASSERT_EQ(run(launch, f.dir + "/two.log"), 0) << text_of(f.dir + "/two.log");
  expect_same_weights(one, two, 5, Fixture::kLr);
}

TEST(DistributedTrain, TwoRanksResumeFromRankZerosCheckpoint) {
  const Fixture f;
  const std::string one = f.dir + "/one", two = f.dir + "/two";
  ASSERT_EQ(run(f.train(one, 6), f.dir + "/one.log"), 0) << text_of(f.dir + "/one.log");
  for (const int64_t steps : {3, 6}) {  // 3 steps, stop; then a fresh pair of ranks resumes
    std::vector<std::string> launch{"launch", "--nproc", "2", "--"};
    std::vector<std::string> train = f.train(two, steps);
    if (steps == 6) train.push_back("--resume");
    launch.insert(launch.end(), train.begin(), train.end());
    ASSERT_EQ(run(launch, f.dir + "/two.log"), 0) << text_of(f.dir + "/two.log");
  }
  expect_same_weights(one, two, 6, Fixture::kLr);
}

TEST(DistributedTrain, ARankThatDiesStopsTheOtherWithAClearError) {
  const Fixture f;
  const std::string out = f.dir + "/run";
  const int port = free_loopback_port();
  std::vector<std::string> train = f.train(out, 1000000);
  train.insert(train.end(), {"--dist-timeout", "30"});
  auto env = [&](int rank) {
    return std::vector<std::string>{"RANK=" + std::to_string(rank), "WORLD_SIZE=2", "MASTER_ADDR=127.0.0.1",
                                    "MASTER_PORT=" + std::to_string(port)};
  };
  const pid_t rank0 = spawn(train, env(0), f.dir + "/rank0.log");
  const pid_t rank1 = spawn(train, env(1), f.dir + "/rank1.log");
  // Wait until they are training together (rank 0 logs every step), then kill rank 1 outright.
  const auto deadline = Clock::now() + std::chrono::seconds(90);
  while (Clock::now() < deadline && read_loss_log(out + "/loss.csv", 1 << 20).size() < 3)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(read_loss_log(out + "/loss.csv", 1 << 20).size(), 3u) << text_of(f.dir + "/rank0.log");
  kill(rank1, SIGKILL);
  waitpid(rank1, nullptr, 0);

  const auto killed_at = Clock::now();
  const int code = wait_for(rank0, 25);  // well inside the 30 s timeout: a closed connection is seen at once
  const double seconds = std::chrono::duration<double>(Clock::now() - killed_at).count();
  const std::string log = text_of(f.dir + "/rank0.log");
  ASSERT_NE(code, -1) << "rank 0 still running 25 s after rank 1 died: " << log;
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("pcmdm: error: data-parallel training, rank 0 of 2"), std::string::npos) << log;
  EXPECT_NE(log.find("another rank stopped, died or cannot be reached"), std::string::npos) << log;
  EXPECT_LT(seconds, 25);
}

TEST(DistributedTrain, LaunchRefusesWhatItSetsItself) {
  const Fixture f;
  std::vector<std::string> launch{"launch", "--nproc", "2", "--"};
  std::vector<std::string> train = f.train(f.dir + "/x", 2);
  train.insert(train.end(), {"--rank", "1"});
  launch.insert(launch.end(), train.begin(), train.end());
  EXPECT_EQ(run(launch, f.dir + "/launch.log"), 2);
  EXPECT_NE(text_of(f.dir + "/launch.log").find("the launcher sets --rank"), std::string::npos)
      << text_of(f.dir + "/launch.log");
  EXPECT_EQ(
      run({"train", "--data", f.data, "--out", f.dir + "/y", "--world-size", "2", "--rank", "2"}, f.dir + "/rank.log"),
      2);
  EXPECT_NE(text_of(f.dir + "/rank.log").find("rank 2 is outside 0..1"), std::string::npos)
      << text_of(f.dir + "/rank.log");
}

}  // namespace
}  // namespace pcmdm
