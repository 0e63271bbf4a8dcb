// `pcmdm train` killed with SIGKILL in the middle of a run, then `--resume`d, ends with the same
// parameters, bit for bit, as a run that was never interrupted. Runs the real binary as a child
// process on a tiny synthetic data set (a few seconds).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "data/dataset_file.h"
#include "io/safetensors.h"
#include "test_support.h"
#include "train/checkpoint.h"
#include "train_test_data.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

constexpr int kSteps = 60;

const std::string kBinary = std::string(PCMDM_BINARY_DIR) + "/pcmdm";

// Starts `pcmdm train ...` with a single CPU thread (so both runs do the same arithmetic).
pid_t start_train(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("PCMDM_THREADS", "1", 1);
    std::vector<char*> argv{const_cast<char*>(kBinary.c_str()), const_cast<char*>("train")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kBinary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// The tiny synthetic data set and the tiny run's config file (`pcmdm train --config` form).
void write_tiny_run_inputs(const std::string& data, const std::string& config) {
  save_dataset(data, testing::synthetic_dataset(3, 2));
  const nlohmann::json c = testing::tiny_run_config().to_json();
  write_file_atomic(
      config,
      nlohmann::json{{"denoiser", c["denoiser"]}, {"text_encoder", c["text_encoder"]["config"]}, {"train", c["train"]}}
          .dump());
}

std::vector<std::string> train_args(const std::string& data, const std::string& config, const std::string& out) {
  return {"--data",       data, "--out",  out, "--config", config, "--steps", std::to_string(kSteps),
          "--save-every", "4",  "--seed", "3", "--quiet"};
}

// Every tensor of the final checkpoint except the wall time: weights, optimiser moments, RNG.
void expect_same_state(const std::string& a_path, const std::string& b_path) {
  const SafeTensorsFile a = read_checkpoint(a_path), b = read_checkpoint(b_path);
  ASSERT_EQ(a.tensors.size(), b.tensors.size());
  int compared = 0;
  for (const auto& [name, t] : a.tensors) {
    if (name == "train.seconds") continue;
    ASSERT_TRUE(b.has(name)) << name;
    EXPECT_EQ(t.data, b.tensors.at(name).data) << name << " differs";
    ++compared;
  }
  EXPECT_GT(compared, 10);
}

TEST(TrainKillResume, SigkillMidRunThenResumeEndsWithTheUninterruptedParameters) {
  const std::string dir = testing::make_temp_dir("kill_resume");
  const std::string data = dir + "/tiny.pcd", config = dir + "/tiny.json";
  write_tiny_run_inputs(data, config);

  const int reference = wait_for(start_train(train_args(data, config, dir + "/reference")));
  ASSERT_TRUE(WIFEXITED(reference) && WEXITSTATUS(reference) == 0) << "reference run failed";

  // Killed as soon as its second checkpoint is on disk: well before step kSteps.
  const std::string killed = dir + "/killed";
  const pid_t pid = start_train(train_args(data, config, killed));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!file_exists(checkpoint_path(killed, 8)) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run ended before it was killed";
  const std::vector<std::string> left = list_checkpoints(killed);
  ASSERT_FALSE(left.empty());
  ASSERT_NE(left.front(), checkpoint_path(killed, kSteps)) << "the run finished before the kill";

  std::vector<std::string> resume = train_args(data, config, killed);
  resume.push_back("--resume");
  const int resumed = wait_for(start_train(resume));
  ASSERT_TRUE(WIFEXITED(resumed) && WEXITSTATUS(resumed) == 0) << "resume failed";
  expect_same_state(checkpoint_path(dir + "/reference", kSteps), checkpoint_path(killed, kSteps));
}

// A checkpoint cut short (a crash while the disk was full, a partial copy) is refused with a
// message and the run resumes from the one before; the end state is still the uninterrupted one.
TEST(TrainKillResume, TruncatedNewestCheckpointFallsBackToThePreviousOne) {
  const std::string dir = testing::make_temp_dir("kill_truncated");
  const std::string data = dir + "/tiny.pcd", config = dir + "/tiny.json";
  write_tiny_run_inputs(data, config);
  std::vector<std::string> args = train_args(data, config, dir + "/run");
  args[7] = "12";  // --steps 12: checkpoints at 8 and 12 are kept
  ASSERT_EQ(wait_for(start_train(args)), 0);
  const std::string newest = checkpoint_path(dir + "/run", 12);
  const std::string bytes = read_file(newest);
  write_file_atomic(newest, bytes.substr(0, bytes.size() / 2));
  args[7] = std::to_string(kSteps);
  args.push_back("--resume");
  ASSERT_EQ(wait_for(start_train(args)), 0);

  args = train_args(data, config, dir + "/reference");
  ASSERT_EQ(wait_for(start_train(args)), 0);
  expect_same_state(checkpoint_path(dir + "/reference", kSteps), checkpoint_path(dir + "/run", kSteps));
}

// --restart-ema only means something for a run that goes on: without --resume it is refused
// before anything is written.
TEST(TrainKillResume, RestartEmaWithoutResumeIsRefused) {
  const std::string dir = testing::make_temp_dir("restart_ema_alone");
  const std::string data = dir + "/tiny.pcd", config = dir + "/tiny.json";
  write_tiny_run_inputs(data, config);
  std::vector<std::string> args = train_args(data, config, dir + "/run");
  args.push_back("--restart-ema");
  const int status = wait_for(start_train(args));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  EXPECT_FALSE(file_exists(dir + "/run/run.json"));
}

}  // namespace
}  // namespace pcmdm
