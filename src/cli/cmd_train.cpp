// pcmdm train: a prepared data set -> a run folder with checkpoints, the loss log and the model
// that `pcmdm generate --model RUN_DIR` loads (docs/TRAINING.md).
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "cli/command.h"
#include "cli/device.h"
#include "data/dataset_file.h"
#include "cli/cpu_threads.h"
#include "train/distributed.h"
#include "train/trainer.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace pcmdm::cli {
namespace {

struct TrainArgs {
  std::string data, out, config_file, arch, history, samples, device = "cpu", threads = "blas";
  int64_t steps = 0, save_every = 0, val_every = 0;
  int batch = 0;
  double lr = 0, weight_decay = 0, grad_clip = 0, text_drop = 0, ema = 0;
  uint64_t seed = 0;
  bool resume = false, restart_ema = false, quiet = false;
  // Data-parallel training; the flags win over RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT.
  int rank = 0, world_size = 1, master_port = 0;
  std::string master_addr, dist_backend = "auto";
  double dist_timeout = 300;
  // Options given on the command line (only these override a config file or a resumed run).
  std::map<std::string, CLI::Option*> opts;
  bool given(const std::string& name) const { return opts.at(name)->count() > 0; }
};

// The flags the user gave, on top of `c`.
RunConfig apply_flags(RunConfig c, const TrainArgs& a) {
  TrainOptions& t = c.train;
  if (a.given("--arch")) {
    if (a.arch == "mdm")
      c.denoiser.past_frames = 0;
    else if (c.denoiser.past_frames == 0)
      c.denoiser.past_frames = 5;  // the authors' h
  }
  if (a.given("--steps")) t.steps = a.steps;
  if (a.given("--batch")) t.batch_size = a.batch;
  if (a.given("--lr")) t.lr = a.lr;
  if (a.given("--weight-decay")) t.weight_decay = a.weight_decay;
  if (a.given("--grad-clip")) t.grad_clip = a.grad_clip;
  if (a.given("--text-drop")) t.text_drop_prob = a.text_drop;
  if (a.given("--history")) t.history = parse_history(a.history, "--history");
  if (a.given("--samples")) t.samples = parse_samples(a.samples, "--samples");
  if (a.given("--save-every")) t.save_every = a.save_every;
  if (a.given("--seed")) t.seed = a.seed;
  if (a.given("--ema")) t.ema_decay = a.ema;
  if (a.given("--val-every")) t.val_every = a.val_every;
  t.validate("pcmdm train");
  return c;
}

// The config of the run already in `dir`: run.json, else the newest checkpoint that verifies.
RunConfig stored_run_config(const std::string& dir) {
  if (file_exists(dir + "/run.json")) return RunConfig::from_json(read_json_file(dir + "/run.json"), dir + "/run.json");
  for (const std::string& path : list_checkpoints(dir)) {
    try {
      return checkpoint_config(read_checkpoint(path), path);
    } catch (const Error&) {
    }
  }
  fail_input("--resume", dir + " holds no training run to resume (no run.json, no usable checkpoint)");
}

RunConfig resolve_config(const TrainArgs& a, const Dataset& dataset) {
  if (!a.resume) {
    check_input(!file_exists(a.out + "/run.json") && list_checkpoints(a.out).empty(), a.out,
                "already holds another training run; continue it with --resume or choose another --out");
    RunConfig base;
    if (!a.config_file.empty()) base = apply_config_file(base, read_json_file(a.config_file), a.config_file);
    return make_run_config(dataset, apply_flags(base, a), a.data);
  }
  const RunConfig stored = stored_run_config(a.out);
  RunConfig c = stored;
  if (!a.config_file.empty()) c = apply_config_file(c, read_json_file(a.config_file), a.config_file);
  c = apply_flags(c, a);
  c.denoiser.feature_dim = stored.denoiser.feature_dim;  // set by the data, not by a config file
  c.denoiser.text_dim = c.text_encoder.dim;
  c.data = stored.data;
  const std::string fingerprint = dataset_fingerprint(dataset);
  check_input(stored.data.value("fingerprint", "") == fingerprint, a.data,
              "is not the data set this run was trained on (" + stored.data.value("file", std::string("?")) +
                  "); resume with that file");
  const std::string conflict = resume_conflict(stored, c);
  check_input(conflict.empty(), a.out, "cannot resume: " + conflict);
  return c;
}

DistributedOptions distributed_options(const TrainArgs& a) {
  DistributedOptions d = apply_distributed_environment({});
  if (a.given("--rank")) d.rank = a.rank;
  if (a.given("--world-size")) d.world_size = a.world_size;
  if (a.given("--master-addr")) d.master_addr = a.master_addr;
  if (a.given("--master-port")) d.master_port = a.master_port;
  d.timeout_seconds = a.dist_timeout;
  d.backend = parse_collective_backend(a.dist_backend, "--dist-backend");
  d.validate("pcmdm train (--rank, --world-size, --master-addr, --master-port, --dist-timeout)");
  return d;
}

// One GPU per rank: plain "cuda" becomes cuda:LOCAL_RANK (as set by pcmdm launch or torchrun).
torch::Device rank_device(torch::Device device, const std::string& name, const DistributedOptions& d) {
  if (!d.distributed() || !device.is_cuda() || name != "cuda") return device;
  const char* local = std::getenv("LOCAL_RANK");
  const int index = local != nullptr && *local != '\0' ? std::atoi(local) : d.rank;
  const int count = int(torch::cuda::device_count());
  return torch::Device(torch::kCUDA, c10::DeviceIndex(count > 0 ? index % count : 0));
}

// Rank 0 resolves the run's config (flags, config file, the stored run) and every rank takes it,
// so that only rank 0 needs the run folder; rank 0's refusal is passed on, not waited out.
RunConfig agree_on_config(const TrainArgs& a, const Dataset& dataset, DataParallelGroup& group) {
  if (group.is_root()) {
    RunConfig c;
    try {
      c = resolve_config(a, dataset);
    } catch (const Error& e) {
      group.share_from_root("run-config", nlohmann::json{{"error", e.what()}}.dump());
      throw;
    }
    group.share_from_root("run-config", nlohmann::json{{"config", c.to_json()}}.dump());
    return c;
  }
  const nlohmann::json shared = nlohmann::json::parse(group.share_from_root("run-config", ""));
  if (shared.contains("error")) fail_input("rank 0", "refused the run: " + shared["error"].get<std::string>());
  RunConfig c = RunConfig::from_json(shared.at("config"), "rank 0's run config");
  check_input(c.data.value("fingerprint", "") == dataset_fingerprint(dataset), a.data,
              "is not the data set rank 0 trains on (" + c.data.value("file", std::string("?")) +
                  "); every rank needs a copy of the same prepared file");
  return c;
}

std::string describe(const RunConfig& c) {
  const DenoiserConfig& d = c.denoiser;
  char s[256];
  std::snprintf(s, sizeof s, "%s: latent %d, %d layers, %d heads, FF %d, h = %d; batch %d, lr %g, history %s, %s",
                d.past_frames > 0 ? "PCMDM" : "MDM", d.latent_dim, d.num_layers, d.num_heads, d.ff_dim, d.past_frames,
                c.train.batch_size, c.train.lr, history_name(c.train.history), samples_name(c.train.samples));
  std::string out = s;
  const TrainOptions& t = c.train;
  char extra[256];
  std::snprintf(
      extra, sizeof extra,
      "; ema %g, warm-up %lld, %s lr, geometric %g/%g/%g, min-SNR %g, history swap/drop %g/%g, text balance %g",
      t.ema_decay, static_cast<long long>(t.warmup_steps), t.lr_schedule.c_str(), t.lambda_pos, t.lambda_vel,
      t.lambda_fc, t.min_snr_gamma, t.history_swap_prob, t.history_drop_prob, t.balance_texts);
  out += extra;
  if (t.std_floor > 0) {
    std::snprintf(extra, sizeof extra, ", std floor %g", t.std_floor);
    out += extra;
  }
  if (d.correction_net_width > 0) {
    std::snprintf(extra, sizeof extra, ", correction net %d over %d frames", d.correction_net_width,
                  d.correction_net_frames);
    out += extra;
  }
  if (t.still_below > 0) {
    std::snprintf(extra, sizeof extra, ", held poses left out (below %g)", t.still_below);
    out += extra;
  }
  if (!t.one_shot_actions.empty()) {
    out += ", one-shot actions cut " + std::to_string(t.one_shot_lead) + " frames before their peak (";
    for (size_t i = 0; i < t.one_shot_actions.size(); ++i) out += (i ? ", " : "") + t.one_shot_actions[i];
    out += ")";
  }
  if (t.freeze_trained) out += ", only the branch trains (the rest frozen)";
  return out + (t.mirror ? ", mirror images" : "");
}

void run_train(const TrainArgs& a) {
  check_input(file_exists(a.data), a.data, "no such data file (make one with pcmdm prepare)");
  if (!a.config_file.empty()) check_input(file_exists(a.config_file), a.config_file, "no such config file");
  apply_flags(RunConfig{}, a);  // bad flag values fail before the data set loads
  const DistributedOptions dist = distributed_options(a);
  const torch::Device device = rank_device(parse_device(a.device), a.device, dist);
  const std::string threads = configure_cpu_threads(parse_cpu_thread_policy(a.threads, "--threads"));
  std::unique_ptr<DataParallelGroup> group;
  if (dist.distributed()) group = DataParallelGroup::connect(dist, device);
  const bool quiet = a.quiet || (group && !group->is_root());  // rank 0 reports for all
  std::unique_ptr<Trainer> trainer;
  RunConfig config;
  {  // the trainer keeps its own normalised copy of the train split; the rest is freed here
    const Dataset dataset = load_dataset(a.data);
    config = group ? agree_on_config(a, dataset, *group) : resolve_config(a, dataset);
    trainer = std::make_unique<Trainer>(dataset, config, a.out, device, group.get());
  }
  auto say = [&](const std::string& line) {
    if (!quiet) std::fprintf(stderr, "%s\n", line.c_str());
  };
  if (a.resume) {
    // Refused before resume() rewrites anything in the run folder.
    check_input(!a.restart_ema || trainer->has_ema(), a.out,
                "--restart-ema: the run keeps no moving average of the weights (ema_decay 0)");
    trainer->resume(say);
    if (a.restart_ema) {
      trainer->restart_ema();
      say("the moving average starts again from the live weights at step " + std::to_string(trainer->step()));
    }
  } else
    trainer->start();
  if (config.train.still_below > 0 || !config.train.one_shot_actions.empty()) {
    const TrainingSet& set = trainer->training_set();
    std::string why;
    char part[160];
    if (config.train.still_below > 0) {
      std::snprintf(part, sizeof part, "a segment sweeping less than %g of its take's typical (upper-quartile) sweep",
                    config.train.still_below);
      why += part;
    }
    if (!config.train.one_shot_actions.empty()) {
      std::string actions;
      for (const std::string& a : config.train.one_shot_actions) actions += (actions.empty() ? "" : ", ") + a;
      std::snprintf(part, sizeof part, "%sno whole %s to cut %d frames before its peak", why.empty() ? "" : "; or ",
                    actions.c_str(), config.train.one_shot_lead);
      why += part;
    }
    say("left out: " + std::to_string(set.left_out()) + " of " + std::to_string(set.size()) + " training samples (" +
        why + ")");
    std::string by_action;
    for (const auto& [action, counts] : set.left_out_by_action())
      if (counts.first > 0)
        by_action += (by_action.empty() ? " " : "; ") + action + " " + std::to_string(counts.first) + "/" +
                     std::to_string(counts.second);
    if (!by_action.empty()) say("  by action (left out / samples):" + by_action);
  }
  say("pcmdm train: " + describe(config) + "; " + std::to_string(config.train.steps) + " steps on " +
      (device.is_cuda() ? "cuda" : "cpu (" + threads + ")") +
      (group ? "; data-parallel, " + std::to_string(group->world_size()) + " ranks (" + group->describe() + "), " +
                   std::to_string(config.train.batch_size / group->world_size()) + " samples each"
             : std::string()));

  install_interrupt_handler();
  const int64_t first = trainer->step();
  Progress progress("train", std::max<int64_t>(1, config.train.steps - first), !quiet);
  double smoothed = -1;
  TrainCallbacks callbacks;
  callbacks.stop_requested = [] { return interrupted(); };
  callbacks.on_message = say;
  callbacks.on_step = [&](const LossRecord& r, double steps_per_second) {
    smoothed = smoothed < 0 ? r.loss : 0.98 * smoothed + 0.02 * r.loss;
    char extra[128];
    std::snprintf(extra, sizeof extra, "step %lld loss %.4f (avg %.4f) %.2f steps/s", static_cast<long long>(r.step),
                  r.loss, smoothed, steps_per_second);
    progress.update(r.step - first, extra);
  };
  const TrainResult result = trainer->run(callbacks);
  if (result.status == TrainResult::Status::NonFinite) fail_internal(result.message);
  if (group) group->barrier();  // no rank reports success before all have finished
  char line[160];
  std::snprintf(line, sizeof line, "loss (mean of the last steps) %.4f", result.recent_loss);
  progress.finish(line);
  say(result.message + "; model in " + a.out + " (model.json, model.safetensors), loss curve " + a.out + "/loss.png");
  if (result.status == TrainResult::Status::Interrupted) std::exit(130);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  auto* sub = app.add_subcommand("train", "Train a PCMDM (or MDM) model on a prepared data set");
  auto& o = a->opts;
  sub->add_option("--data", a->data, "Prepared data set (.pcd, from pcmdm prepare)")->required();
  sub->add_option("--out", a->out, "Run folder: checkpoints, loss.csv, loss.png and the model")->required();
  o["--config"] =
      sub->add_option("--config", a->config_file,
                      "JSON: DenoiserConfig keys (configs/*.json) or {\"denoiser\", \"text_encoder\", \"train\"}");
  o["--arch"] = sub->add_option("--arch", a->arch, "pcmdm (past-conditioned) or mdm (past_frames = 0)")
                    ->check(CLI::IsMember({"mdm", "pcmdm"}));
  o["--steps"] = sub->add_option("--steps", a->steps, "Total optimiser steps of the run (default 100000)");
  o["--batch"] = sub->add_option("--batch", a->batch, "Batch size in samples (default 32)");
  o["--lr"] = sub->add_option("--lr", a->lr, "AdamW learning rate (default 1e-4)");
  o["--weight-decay"] = sub->add_option("--weight-decay", a->weight_decay, "AdamW weight decay (default 0)");
  o["--grad-clip"] = sub->add_option("--grad-clip", a->grad_clip, "Clip the gradient's global norm (default 0 = off)");
  o["--text-drop"] =
      sub->add_option("--text-drop", a->text_drop, "Probability of training without text (CFG, default 0.1)");
  o["--history"] = sub->add_option("--history", a->history,
                                   "Past frames of segment 2 from the model's prediction "
                                   "of segment 1 (model, default) or the ground truth (gt)");
  o["--samples"] = sub->add_option("--samples", a->samples, "Train on pairs (default), single clips, or both");
  o["--save-every"] = sub->add_option("--save-every", a->save_every, "Checkpoint every N steps (default 1000)");
  o["--seed"] = sub->add_option("--seed", a->seed, "Random seed (default 0)");
  o["--ema"] = sub->add_option(
      "--ema", a->ema, "Decay of the weights' moving average, saved as the model (e.g. 0.999; default 0 = off)");
  o["--val-every"] = sub->add_option("--val-every", a->val_every,
                                     "Validation measures every N steps into val.csv / val.png (default 0 = off)");
  sub->add_option("--device", a->device, "cpu or cuda")->capture_default_str();
  sub->add_option("--threads", a->threads,
                  "CPU cores: blas (OpenBLAS threads, torch 1), torch (torch threads, OpenBLAS 1) or stock")
      ->capture_default_str();
  sub->add_flag("--resume", a->resume, "Continue the run in --out from its newest valid checkpoint");
  sub->add_flag("--restart-ema", a->restart_ema,
                "With --resume: restart the weights' moving average from the live weights (a branch whose "
                "parameterisation changed)")
      ->needs("--resume");
  o["--rank"] = sub->add_option("--rank", a->rank, "Data-parallel: this process's rank, 0..world-1 (else $RANK)");
  o["--world-size"] = sub->add_option("--world-size", a->world_size,
                                      "Data-parallel: number of processes (else $WORLD_SIZE, else 1); "
                                      "--batch is the global batch, split over them");
  o["--master-addr"] = sub->add_option("--master-addr", a->master_addr,
                                       "Data-parallel: host of rank 0's rendezvous store (else $MASTER_ADDR, "
                                       "else 127.0.0.1)");
  o["--master-port"] =
      sub->add_option("--master-port", a->master_port, "Data-parallel: its TCP port (else $MASTER_PORT, else 29500)");
  sub->add_option("--dist-timeout", a->dist_timeout,
                  "Data-parallel: seconds to wait for the other ranks (rendezvous, each collective)")
      ->capture_default_str();
  sub->add_option("--dist-backend", a->dist_backend,
                  "Data-parallel: auto (nccl for cuda where built, else gloo), gloo or nccl")
      ->capture_default_str();
  sub->add_flag("--quiet", a->quiet, "No progress output");
  sub->callback([a] { run_train(*a); });
}

PCMDM_REGISTER_COMMAND(setup, 20);

}  // namespace
}  // namespace pcmdm::cli
