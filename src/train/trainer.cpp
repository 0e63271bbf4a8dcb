#include "train/trainer.h"

#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "data/prepare.h"
#include "model/motion_model.h"
#include "motion/mirror.h"
#include "train/batch_shard.h"
#include "train/distributed.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

constexpr int kValidationPairs = 64;
// Step indices of the 1000-step schedule: nearly clean, then up to heavy noise.
constexpr int kValidationLevels[] = {10, 100, 250, 500, 750};

// The normalisation's deviations with the run's floor (TrainOptions::std_floor; 0 = as they are).
std::vector<float> floored(std::vector<float> std, double floor) {
  for (float& sd : std) sd = std::max(sd, float(floor));
  return std;
}

uLong crc_bytes(uLong crc, const void* data, size_t n) {
  return crc32(crc, reinterpret_cast<const Bytef*>(data), uInt(n));
}

// The weights that train; with `freeze_trained` only the branch's (is_branch_add), the others stop
// requiring gradients, so the backward pass stays inside the branch.
AdamW::NamedParams trained_parameters(torch::nn::Module& denoiser, torch::nn::Module& text, bool freeze_trained) {
  AdamW::NamedParams params;
  for (const auto& p : denoiser.named_parameters(true)) {
    if (freeze_trained && !is_branch_add(p.key()))
      p.value().requires_grad_(false);
    else
      params.emplace_back("denoiser." + p.key(), p.value());
  }
  for (const auto& p : text.named_parameters(true)) {
    if (freeze_trained)
      p.value().requires_grad_(false);
    else
      params.emplace_back("text." + p.key(), p.value());
  }
  return params;
}

double mean_of_last(const std::vector<LossRecord>& log, size_t n) {
  if (log.empty() || n == 0) return 0;
  const size_t k = std::min(n, log.size());
  double sum = 0;
  for (size_t i = log.size() - k; i < log.size(); ++i) sum += log[i].loss;
  return sum / double(k);
}

int64_t newest_checkpoint_step(const std::string& run_dir) {
  const auto all = list_checkpoints(run_dir);
  if (all.empty()) return -1;
  const std::string name = all.front().substr(all.front().rfind('/') + 1);
  return std::stoll(name.substr(std::string("checkpoint-").size()));
}

// "the loss is NaN at step 5; training stopped without saving. The last good checkpoint (step 4)
// is kept; ..."
std::string non_finite_message(double loss, double grad_norm, int64_t step, int64_t good_step) {
  const bool loss_bad = !std::isfinite(loss);
  const double bad = loss_bad ? loss : grad_norm;
  std::string m = std::string(loss_bad ? "the loss" : "the gradient") + " is " +
                  (std::isnan(bad) ? "NaN" : "infinite") + " at step " + std::to_string(step) +
                  "; training stopped without saving. ";
  m += good_step >= 0 ? "The last good checkpoint (step " + std::to_string(good_step) + ") is kept"
                      : std::string("No checkpoint was written yet");
  return m + "; try a lower --lr or --grad-clip";
}

}  // namespace

std::string dataset_fingerprint(const Dataset& d) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc_bytes(crc, d.name.data(), d.name.size());
  crc = crc_bytes(crc, &d.dim, sizeof d.dim);
  crc = crc_bytes(crc, d.mean.data(), d.mean.size() * sizeof(float));
  crc = crc_bytes(crc, d.std.data(), d.std.size() * sizeof(float));
  for (const auto* samples : {&d.clips, &d.pairs}) {
    const uint64_t n = samples->size();
    crc = crc_bytes(crc, &n, sizeof n);
    for (const Sample& s : *samples) {
      crc = crc_bytes(crc, s.source.data(), s.source.size());
      const int32_t fields[3] = {int32_t(s.split), s.first_frame, s.n_frames()};
      crc = crc_bytes(crc, fields, sizeof fields);
    }
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
  return hex;
}

RunConfig make_run_config(const Dataset& dataset, RunConfig c, const std::string& data_file) {
  const std::string where = "training config";
  c.denoiser.feature_dim = dataset.dim;
  c.denoiser.text_dim = c.text_encoder.dim;
  c.denoiser.validate(where);
  c.train.validate(where);
  check_input(c.denoiser.max_frames >= dataset.max_len, where,
              "max_frames " + std::to_string(c.denoiser.max_frames) + " is below the data's longest segment (" +
                  std::to_string(dataset.max_len) + " frames)");
  std::vector<std::string> texts = all_texts(dataset);
  if (c.train.mirror)  // the mirror images' texts too ("left" where the data only says "right")
    for (size_t i = 0, n = texts.size(); i < n; ++i) texts.push_back(mirror_text(texts[i]));
  c.vocabulary = WordTokenizer::build(texts);
  c.data = {{"file", data_file},  {"name", dataset.name},          {"fingerprint", dataset_fingerprint(dataset)},
            {"fps", dataset.fps}, {"clips", dataset.clips.size()}, {"pairs", dataset.pairs.size()}};
  if (dataset.name == "bandai")
    c.data["licence"] = "CC BY-NC 4.0 (Bandai Namco Research Motion dataset): non-commercial use only";
  return c;
}

Trainer::Trainer(const Dataset& dataset, RunConfig config, std::string run_dir, torch::Device device,
                 DataParallelGroup* group)
    : config_(std::move(config)),
      skeleton_(dataset.skeleton),
      fps_(dataset.fps),
      feature_options_(dataset.feature_options),
      mean_(dataset.mean),
      std_(floored(dataset.std, config_.train.std_floor)),
      min_len_(dataset.min_len),
      max_len_(dataset.max_len),
      run_dir_(std::move(run_dir)),
      device_(device),
      group_(group != nullptr && group->world_size() > 1 ? group : nullptr),
      diffusion_(GaussianDiffusion::cosine(config_.train.num_timesteps, config_.train.num_timesteps, device)),
      training_set_(dataset, config_.train.samples, config_.train.seed, Split::Train, config_.train.mirror, std_),
      rng_(config_.train.seed) {
  training_set_.balance_texts(config_.train.balance_texts);
  training_set_.leave_out_still(config_.train.still_below);
  training_set_.align_one_shot({config_.train.one_shot_actions.begin(), config_.train.one_shot_actions.end()},
                               config_.train.one_shot_lead);
  check_input(config_.denoiser.feature_dim == dataset.dim, "training config",
              "feature_dim does not match the data (" + std::to_string(dataset.dim) + ")");
  check_input(config_.train.samples == SampleSource::Clips ||
                  config_.denoiser.past_frames <= training_set_.min_segment_frames(),
              "training config",
              "past_frames " + std::to_string(config_.denoiser.past_frames) +
                  " exceeds the shortest training segment (" + std::to_string(training_set_.min_segment_frames()) +
                  " frames)");
  if (group_ != nullptr)
    check_input(config_.train.batch_size % group_->world_size() == 0, "training config",
                "batch " + std::to_string(config_.train.batch_size) + " is not a multiple of the world size " +
                    std::to_string(group_->world_size()) +
                    " (the batch is global: each rank takes batch / world size)");
  torch::manual_seed(config_.train.seed);  // the initial weights
  denoiser_ = Denoiser(config_.denoiser);
  text_ = BuiltinTextEncoder(config_.text_encoder, config_.vocabulary);
  denoiser_->to(device_);
  text_->to(device_);
  denoiser_->train();
  text_->train();
  AdamWOptions adam;
  adam.lr = config_.train.lr;
  adam.weight_decay = config_.train.weight_decay;
  const TrainOptions& o = config_.train;
  optimizer_.emplace(trained_parameters(*denoiser_, *text_, o.freeze_trained), adam);
  check_input(!optimizer_->params().empty(), "training config",
              "freeze_trained: the denoiser has no branch weights to train (switch on correction_net_width, "
              "learned_filter_taps or time_film)");
  if (o.freeze_trained) {  // the frozen network computes what it samples: no dropout
    denoiser_->eval();
    text_->eval();
  }
  progress_.rng = rng_.state();
  if (o.ema_decay > 0) {
    ema_denoiser_ = Denoiser(config_.denoiser);
    ema_text_ = BuiltinTextEncoder(config_.text_encoder, config_.vocabulary);
    ema_denoiser_->to(device_);
    ema_text_->to(device_);
    ema_denoiser_->eval();
    ema_text_->eval();
    copy_weights_to_ema();
  }
  if (o.lambda_pos > 0 || o.lambda_vel > 0 || o.lambda_fc > 0 || o.val_every > 0)
    kinematics_ = std::make_unique<FeatureKinematics>(skeleton_, mean_, std_, fps_, device_);
  if (group_ != nullptr)
    check_input(o.history_swap_prob == 0 && o.history_drop_prob == 0, "training config",
                "history augmentation (history_swap_prob, history_drop_prob) is not supported with data-parallel "
                "training yet; train in one process");
  if (o.val_every > 0) {
    try {
      TrainingSet val(dataset, SampleSource::Pairs, 0, Split::Val, false, std_);
      BatchPlan plan;
      const std::vector<size_t> rows = spread_subset(size_t(val.size()), kValidationPairs);
      for (size_t k = 0; k < rows.size(); ++k) {
        plan.items.push_back(int64_t(rows[k]));
        plan.phrasing_first.push_back(0);
        plan.pair_rows.push_back(int64_t(k));
        plan.phrasing_second.push_back(0);
      }
      val_batch_ = val.materialise(plan, 0, plan.rows()).to(device_);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::BadInput) throw;  // no validation pairs: no validation measures
    }
  }
}

ObjectiveOptions Trainer::objective_options() const {
  const TrainOptions& o = config_.train;
  ObjectiveOptions opt;
  opt.history = o.history;
  opt.min_snr_gamma = o.min_snr_gamma;
  opt.kinematics = kinematics_.get();
  opt.geometric = {o.lambda_pos, o.lambda_vel, o.lambda_fc};
  return opt;
}

// The parameters (and, with `buffers`, the buffers) of a denoiser and its text encoder, in one
// fixed order: the live modules and their moving average line up entry by entry.
static std::vector<torch::Tensor> state_of(const torch::nn::Module& denoiser, const torch::nn::Module& text,
                                           bool buffers) {
  std::vector<torch::Tensor> out;
  for (const torch::nn::Module* m : {&denoiser, &text}) {
    for (const auto& p : m->parameters(true)) out.push_back(p);
    if (buffers)
      for (const auto& b : m->buffers(true)) out.push_back(b);
  }
  return out;
}

std::vector<torch::Tensor> Trainer::ema_tensors() const { return state_of(*ema_denoiser_, *ema_text_, true); }

void Trainer::restart_ema() {
  check_input(bool(ema_denoiser_), run_dir_, "--restart-ema: the run keeps no moving average (ema_decay 0)");
  copy_weights_to_ema();
}

void Trainer::copy_weights_to_ema() {
  torch::NoGradGuard no_grad;
  const std::vector<torch::Tensor> live = state_of(*denoiser_, *text_, true), ema = ema_tensors();
  for (size_t i = 0; i < ema.size(); ++i) ema[i].copy_(live[i]);
}

// ema <- d ema + (1 - d) theta, with d warmed up as min(decay, (1 + step) / (10 + step)) so the
// first steps' random weights fade quickly (the usual EMA warm-up of diffusion training code).
void Trainer::update_ema(int64_t step) {
  torch::NoGradGuard no_grad;
  const double d = std::min(config_.train.ema_decay, (1.0 + double(step)) / (10.0 + double(step)));
  const std::vector<torch::Tensor> live = state_of(*denoiser_, *text_, false),
                                   ema = state_of(*ema_denoiser_, *ema_text_, false);
  for (size_t i = 0; i < ema.size(); ++i)
    if (live[i].requires_grad()) ema[i].mul_(d).add_(live[i], 1.0 - d);  // frozen weights equal their average
}

void Trainer::freeze_at_ema() {
  torch::NoGradGuard no_grad;
  const std::vector<torch::Tensor> live = state_of(*denoiser_, *text_, true), ema = ema_tensors();
  for (size_t i = 0; i < ema.size(); ++i)
    if (!live[i].requires_grad()) live[i].copy_(ema[i]);
}

ValidationRecord Trainer::validate() {
  ValidationRecord r;
  r.step = progress_.step;
  r.seconds = progress_.seconds;
  if (!val_batch_) return r;
  // The modules that sample: the moving average when there is one.
  DenoiserImpl& net = ema_denoiser_ ? *ema_denoiser_ : *denoiser_;
  BuiltinTextEncoderImpl& text = ema_text_ ? *ema_text_ : *text_;
  const bool was_training = net.is_training();
  net.eval();
  text.eval();
  torch::NoGradGuard no_grad;
  const TrainBatch& batch = *val_batch_;
  const int64_t rows = batch.first.rows(), pairs = batch.second.rows();
  double joint = 0, velocity = 0;
  for (int level : kValidationLevels) {
    StepDraws d;
    d.t = torch::full({rows}, int64_t(level), torch::kInt64).to(device_);
    d.keep_text_first = torch::ones({rows}, torch::kBool).to(device_);
    d.keep_text_second = torch::ones({pairs}, torch::kBool).to(device_);
    torch::manual_seed(uint64_t(level) + 12345);  // the same noise at every validation
    d.noise_first = torch::randn(batch.first.x0.sizes(), batch.first.x0.options());
    d.noise_second = torch::randn(batch.second.x0.sizes(), batch.second.x0.options());
    ObjectiveOptions opt;
    opt.history = config_.train.history;
    opt.kinematics = kinematics_.get();
    opt.geometric = {1.0, 1.0, 0.0};
    const ObjectiveTerms terms = pair_objective(net, text, diffusion_, batch, d, opt);
    r.x0_mse_per_level.push_back(terms.x0_mse.item<double>() / 2.0);  // per segment
    joint += std::sqrt(terms.geometric.position.item<double>() / 2.0);
    velocity += std::sqrt(terms.geometric.velocity.item<double>() / 2.0);
  }
  for (double v : r.x0_mse_per_level) r.x0_mse += v / double(r.x0_mse_per_level.size());
  r.joint_error = joint / double(r.x0_mse_per_level.size());
  r.velocity_error = velocity / double(r.x0_mse_per_level.size());
  if (was_training && !ema_denoiser_) {
    denoiser_->train();
    text_->train();
  }
  return r;
}

bool Trainer::writes_files() const { return group_ == nullptr || group_->is_root(); }

void Trainer::start() {
  check_input(!config_.train.freeze_trained, "training config",
              "freeze_trained trains a branch on a trained network: use it with --resume");
  log_.clear();
  if (writes_files()) {
    check_input(!file_exists(run_dir_ + "/run.json") && list_checkpoints(run_dir_).empty(), run_dir_,
                "already holds a training run; continue it with --resume or choose another --out");
    make_directories(run_dir_);
    write_file_atomic(run_dir_ + "/run.json", config_.to_json().dump(2) + "\n");
    write_loss_log(run_dir_ + "/loss.csv", log_);
  }
  if (group_ != nullptr) adopt_root_state();
}

void Trainer::adopt_root_state() {
  // The small things through the store: progress, and which parameters have AdamW state yet.
  nlohmann::json mine = {{"step", progress_.step},
                         {"rng", progress_.rng},
                         {"seconds", progress_.seconds},
                         {"parameters", optimizer_->params().size()},
                         {"state", nlohmann::json::array()}};
  for (const auto& [name, st] : optimizer_->state()) mine["state"].push_back(name);
  const nlohmann::json root = nlohmann::json::parse(group_->share_from_root("trainer-state", mine.dump()));
  check_input(root.at("parameters").get<size_t>() == optimizer_->params().size(), group_->describe(),
              "rank 0's model has another number of parameters (its run config differs)");
  progress_.step = root.at("step").get<int64_t>();
  progress_.rng = root.at("rng").get<TrainRng::State>();
  progress_.seconds = root.at("seconds").get<double>();
  rng_ = TrainRng::from_state(progress_.rng);

  std::map<std::string, torch::Tensor> by_name(optimizer_->params().begin(), optimizer_->params().end());
  std::vector<torch::Tensor> tensors = optimizer_->param_tensors();
  if (ema_denoiser_)
    for (const torch::Tensor& t : ema_tensors()) tensors.push_back(t);
  if (config_.train.freeze_trained)  // the frozen weights are in no optimiser
    for (const torch::Tensor& t : state_of(*denoiser_, *text_, false))
      if (!t.requires_grad()) tensors.push_back(t);
  std::vector<std::string> with_state = root.at("state").get<std::vector<std::string>>();
  for (const std::string& name : with_state) {
    check_input(by_name.count(name) > 0, group_->describe(), "rank 0 has optimiser state for unknown " + name);
    AdamWParamState& st = optimizer_->state()[name];
    if (!st.exp_avg.defined()) {
      st.exp_avg = torch::zeros_like(by_name[name]);
      st.exp_avg_sq = torch::zeros_like(by_name[name]);
    }
    tensors.push_back(st.exp_avg);
    tensors.push_back(st.exp_avg_sq);
  }
  std::vector<int64_t> steps;
  for (const std::string& name : with_state) steps.push_back(optimizer_->state()[name].step);
  torch::Tensor step_counts = torch::tensor(steps, torch::kInt64);
  if (!steps.empty()) tensors.push_back(step_counts);
  group_->broadcast_from_root(tensors);
  for (size_t i = 0; i < with_state.size(); ++i)
    optimizer_->state()[with_state[i]].step = step_counts[int64_t(i)].item<int64_t>();
}

void Trainer::resume(const std::function<void(const std::string&)>& on_message) {
  if (!writes_files()) return adopt_root_state();
  const std::vector<std::string> checkpoints = list_checkpoints(run_dir_);
  check_input(!checkpoints.empty(), run_dir_, "no checkpoint to resume from (no checkpoint-*.safetensors)");
  std::string refused;
  for (const std::string& path : checkpoints) {
    SafeTensorsFile f;
    try {
      f = read_checkpoint(path);
    } catch (const Error& e) {
      refused += std::string(refused.empty() ? "" : "; ") + e.what();
      if (on_message) on_message(std::string(e.what()) + "; trying the previous checkpoint");
      continue;
    }
    const std::string conflict = resume_conflict(checkpoint_config(f, path), config_);
    check_input(conflict.empty(), path, "cannot resume: " + conflict);
    restore_checkpoint(f, path, *denoiser_, *text_, *optimizer_, progress_);
    if (ema_denoiser_ && !restore_ema(f, path, *ema_denoiser_, *ema_text_)) {
      copy_weights_to_ema();
      if (on_message) on_message("the checkpoint has no moving average of the weights; it starts here");
    }
    if (ema_denoiser_ && config_.train.freeze_trained) {
      freeze_at_ema();
      if (on_message) on_message("freeze_trained: the network is frozen at its moving average; only the branch trains");
    }
    rng_ = TrainRng::from_state(progress_.rng);
    log_ = read_loss_log(run_dir_ + "/loss.csv", progress_.step);
    write_loss_log(run_dir_ + "/loss.csv", log_);  // drops the lines of steps to be redone
    if (file_exists(run_dir_ + "/val.csv")) {
      val_log_ = parse_validation_csv(read_file(run_dir_ + "/val.csv"), progress_.step);
      write_file_atomic(run_dir_ + "/val.csv",
                        format_validation_csv(val_log_, {std::begin(kValidationLevels), std::end(kValidationLevels)}));
    }
    write_file_atomic(run_dir_ + "/run.json", config_.to_json().dump(2) + "\n");
    if (on_message) on_message("resuming " + path + " at step " + std::to_string(progress_.step));
    if (group_ != nullptr) adopt_root_state();
    return;
  }
  fail_input(run_dir_, "no usable checkpoint: " + refused);
}

torch::Tensor Trainer::step_loss(const TrainCallbacks& callbacks, int64_t step) {
  if (group_ != nullptr) {
    torch::Tensor loss = shard_loss();
    return callbacks.transform_loss ? callbacks.transform_loss(loss, step) : loss;
  }
  const TrainOptions& o = config_.train;
  const TrainBatch batch = training_set_.batch(progress_.step, o.batch_size, rng_).to(device_);
  StepDraws draws = draw_step(rng_, batch.first.rows(), batch.second.rows(), o.num_timesteps, o.text_drop_prob,
                              o.history_swap_prob, o.history_drop_prob);
  draws.t = draws.t.to(device_);
  draws.keep_text_first = draws.keep_text_first.to(device_);
  draws.keep_text_second = draws.keep_text_second.to(device_);
  torch::manual_seed(draws.torch_seed);  // this step's noise and dropout
  torch::Tensor loss = pair_objective(*denoiser_, *text_, diffusion_, batch, draws, objective_options()).loss;
  if (callbacks.transform_loss) loss = callbacks.transform_loss(loss, step);
  return loss;
}

torch::Tensor Trainer::shard_loss() {
  const TrainOptions& o = config_.train;
  const BatchPlan plan = training_set_.plan(progress_.step, o.batch_size, rng_);
  const int64_t rows = plan.rows(), pairs = int64_t(plan.pair_rows.size()), dim = training_set_.dim();
  StepDraws global = draw_step(rng_, rows, pairs, o.num_timesteps, o.text_drop_prob);
  // The whole batch's noise, drawn as one process draws it (segment 1, then segment 2).
  torch::manual_seed(global.torch_seed);
  const auto on_device = torch::TensorOptions().dtype(torch::kFloat32).device(device_);
  global.noise_first = torch::randn({rows, training_set_.longest_first(plan), dim}, on_device);
  if (pairs > 0) global.noise_second = torch::randn({pairs, training_set_.longest_second(plan), dim}, on_device);
  StepShard shard = shard_step(training_set_, plan, global, group_->rank(), group_->world_size());
  uint64_t dropout_seed = global.torch_seed + uint64_t(group_->rank());
  torch::manual_seed(splitmix64(dropout_seed) >> 1);  // each rank its own dropout masks

  const TrainBatch batch = shard.batch.to(device_);
  StepDraws& draws = shard.draws;
  draws.t = draws.t.to(device_);
  draws.keep_text_first = draws.keep_text_first.to(device_);
  draws.keep_text_second = draws.keep_text_second.to(device_);
  const ObjectiveTerms terms = pair_objective(*denoiser_, *text_, diffusion_, batch, draws, objective_options());
  return terms.first + terms.second * shard.second_weight;
}

double Trainer::clip_gradients() {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> norms;
  for (const auto& [name, p] : optimizer_->params())
    if (p.grad().defined()) norms.push_back(p.grad().norm(2));
  if (norms.empty()) return 0;
  const double total = torch::stack(norms).norm(2).item<double>();
  const double max_norm = config_.train.grad_clip;
  if (max_norm > 0 && total > max_norm) {
    const double scale = max_norm / (total + 1e-6);
    for (const auto& [name, p] : optimizer_->params())
      if (p.grad().defined()) p.mutable_grad().mul_(scale);
  }
  return total;
}

TrainResult Trainer::run(const TrainCallbacks& callbacks) {
  using clock = std::chrono::steady_clock;
  const auto session_start = clock::now();
  const double seconds_before = progress_.seconds;
  const int64_t first_step = progress_.step, total = config_.train.steps;
  const std::string csv = run_dir_ + "/loss.csv";
  size_t session_records = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - session_start).count(); };
  TrainResult result;

  while (progress_.step < total) {
    const bool stop = callbacks.stop_requested && callbacks.stop_requested();
    if (stop && group_ == nullptr) {
      save();
      result.status = TrainResult::Status::Interrupted;
      result.message =
          "interrupted at step " + std::to_string(progress_.step) + "; saved a checkpoint (resume with --resume)";
      break;
    }
    const int64_t step = progress_.step + 1;
    const double lr = config_.train.lr_at(step);
    optimizer_->set_lr(lr);
    optimizer_->zero_grad();
    torch::Tensor loss = step_loss(callbacks, step);
    double value = loss.item<double>();
    if (group_ != nullptr) {  // the global loss, and whether any rank was asked to stop
      const std::vector<double> sums = group_->sum({value, stop ? 1.0 : 0.0});
      if (sums[1] > 0) {
        save();
        result.status = TrainResult::Status::Interrupted;
        result.message =
            "interrupted at step " + std::to_string(progress_.step) + "; saved a checkpoint (resume with --resume)";
        break;
      }
      value = sums[0] / group_->world_size();
    }
    double grad_norm = NAN;
    if (std::isfinite(value)) {
      loss.backward();
      if (group_ != nullptr) group_->average_gradients(optimizer_->param_tensors());
      grad_norm = clip_gradients();
    }
    if (!std::isfinite(value) || !std::isfinite(grad_norm)) {
      result.status = TrainResult::Status::NonFinite;
      result.message = non_finite_message(value, grad_norm, step, newest_checkpoint_step(run_dir_));
      break;
    }
    optimizer_->step();
    if (ema_denoiser_) update_ema(step);
    progress_.step = step;
    progress_.rng = rng_.state();
    progress_.seconds = seconds_before + elapsed();
    const LossRecord record{step, value, lr, progress_.seconds, grad_norm};
    log_.push_back(record);
    ++session_records;
    if (writes_files()) std::ofstream(csv, std::ios::app) << format_loss_line(record);
    if (callbacks.on_step) callbacks.on_step(record, double(step - first_step) / std::max(elapsed(), 1e-9));
    const int64_t val_every = config_.train.val_every;
    if (val_every > 0 && val_batch_ && (step % val_every == 0 || step == total) && writes_files()) {
      val_log_.push_back(validate());
      write_file_atomic(run_dir_ + "/val.csv",
                        format_validation_csv(val_log_, {std::begin(kValidationLevels), std::end(kValidationLevels)}));
      if (callbacks.on_message) {
        char line[160];
        std::snprintf(line, sizeof line,
                      "validation at step %lld: x0 MSE %.4f, joint error %.3f m, velocity error %.4f m/frame",
                      static_cast<long long>(step), val_log_.back().x0_mse, val_log_.back().joint_error,
                      val_log_.back().velocity_error);
        callbacks.on_message(line);
      }
    }
    if (step % config_.train.save_every == 0 || step == total) save();
  }
  // A resume with no steps left (e.g. --steps equal to the checkpoint's) still leaves the model
  // folder of that checkpoint: the way to sample from any committed resume state.
  if (progress_.step == first_step && result.status == TrainResult::Status::Finished) save_model();
  result.step = progress_.step;
  result.recent_loss = mean_of_last(log_, std::min<size_t>(session_records, 100));
  if (result.status == TrainResult::Status::Finished)
    result.message = "trained to step " + std::to_string(progress_.step);
  return result;
}

void Trainer::save() {
  if (!writes_files()) return;
  write_checkpoint(
      run_dir_,
      make_checkpoint(*denoiser_, *text_, *optimizer_, progress_, config_, mean_, std_,
                      ema_denoiser_ ? ema_denoiser_.get() : nullptr, ema_text_ ? ema_text_.get() : nullptr),
      progress_.step, config_.train.keep_checkpoints);
  save_model();
}

void Trainer::save_model() {
  if (!writes_files()) return;
  MotionModel model;
  model.config = config_.denoiser;
  // The moving average samples better than the live weights; it is what a run ships.
  model.denoiser = ema_denoiser_ ? ema_denoiser_ : denoiser_;
  model.text_encoder = ema_denoiser_ ? ema_text_.ptr() : text_.ptr();
  model.text_module = ema_denoiser_ ? ema_text_.ptr() : text_.ptr();
  model.mean = mean_;
  model.std = std_;
  model.skeleton = skeleton_;
  model.fps = fps_;
  model.feature_options = feature_options_;
  model.min_frames = min_len_;
  model.max_frames = max_len_;
  model.provenance = {{"data", config_.data},
                      {"arch", config_.denoiser.past_frames > 0 ? "pcmdm" : "mdm"},
                      {"step", progress_.step},
                      {"recent_loss", mean_of_last(log_, 100)},
                      {"train", config_.train.to_json()},
                      {"text_encoder", "builtin"},
                      {"weights", ema_denoiser_ ? "ema" : "live"}};
  model.save(run_dir_);
  plot_loss_curve(log_, run_dir_ + "/loss.png",
                  "pcmdm train: " + std::string(config_.denoiser.past_frames > 0 ? "PCMDM" : "MDM") + " on " +
                      config_.data.value("name", std::string("data")));
  if (!val_log_.empty())
    plot_validation_curve(
        val_log_, run_dir_ + "/val.png",
        "pcmdm train: validation measures (" + std::string(ema_denoiser_ ? "EMA weights" : "weights") + ")");
}

}  // namespace pcmdm
