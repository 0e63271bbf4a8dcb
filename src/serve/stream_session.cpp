#include "serve/stream_session.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include "io/bvh.h"
#include "sampling/guided_denoiser.h"
#include "sampling/segment_windows.h"
#include "serve/http_error.h"
#include "motion/up_axis.h"
#include "serve/motion_document.h"
#include "text/builtin_text_encoder.h"
#include "util/error.h"

namespace pcmdm {
namespace {

std::unique_ptr<ReverseProcess> make_reverse(const GaussianDiffusion& diffusion, bool ddim) {
  if (ddim) return std::make_unique<DdimReverse>(diffusion, 0.0);
  return std::make_unique<AncestralReverse>(diffusion);
}

// A closed vocabulary refuses unknown words before any work is queued (the error names them).
void check_words(const MotionModel& model, const std::string& text) {
  if (auto* builtin = dynamic_cast<const BuiltinTextEncoderImpl*>(model.text_module.get()))
    builtin->tokenizer().encode(text);
}

}  // namespace

std::string random_session_id() {
  static std::mutex mutex;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard<std::mutex> lock(mutex);
  char id[33];
  std::snprintf(id, sizeof id, "%016llx%016llx", (unsigned long long)rng(), (unsigned long long)rng());
  return id;
}

StreamSession::StreamSession(std::string id, SessionSettings settings, const MotionModel& model)
    : id_(std::move(id)),
      settings_(settings),
      diffusion_(GaussianDiffusion::cosine(1000, settings.steps, model.device(), settings.ddim)),
      reverse_(make_reverse(diffusion_, settings.ddim)),
      noise_(settings.seed, model.device()),
      last_used_(std::chrono::steady_clock::now()) {
  motion_.fps = model.fps;
  motion_.skeleton = model.skeleton;
  Motion empty;
  convert_to_y_up(motion_.skeleton, empty);
  motion_.motion.fps = model.fps;
  motion_.motion.n_joints = model.skeleton.n_joints();
}

int StreamSession::n_segments() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return int(prompts_.size());
}

int StreamSession::n_frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return canvas_.defined() ? int(canvas_.size(0)) : 0;
}

int StreamSession::check_append(const MotionModel& model, const Prompt& prompt, const ServeLimits& limits) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const int index = int(prompts_.size());
  if (index >= limits.max_segments_per_session)
    throw HttpError(
        409, "session " + id_ + " already has " + std::to_string(index) + " segments, the most one session may have");
  const int n = stream_frames_for(model, prompt, index);
  check_words(model, prompt.text);
  const std::vector<int> windows = window_lengths(n, model.max_frames);
  const int k = settings_.inpaint_frames, r = settings_.revise_frames;
  const std::string where = "prompt " + std::to_string(index + 1);
  for (size_t w = 0; w < windows.size(); ++w) {
    if (index == 0 && w == 0) continue;  // the first window of a session continues nothing
    check_input(k + r + windows[w] <= model.config.max_frames, where,
                std::to_string(windows[w]) + " frames plus " + std::to_string(k + r) +
                    " inpainted and revised frames is longer than the model supports (" +
                    std::to_string(model.config.max_frames) + " frames)");
    const int before = w > 0 ? windows[w - 1] : window_lengths(n_frames_.back(), model.max_frames).back();
    check_input(before >= k + r, where,
                "the previous segment (" + std::to_string(before) + " frames) is shorter than the " +
                    std::to_string(k + r) + " inpainted and revised frames");
  }
  return n;
}

int StreamSession::append(MotionModel& model, const Prompt& prompt, const std::function<void(int, int)>& on_step) {
  torch::InferenceMode inference;
  torch::Tensor canvas;
  int index;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    canvas = canvas_;
    index = int(prompts_.size());
  }
  const int n = stream_frames_for(model, prompt, index);
  const torch::Tensor text_emb = model.text_encoder->encode({prompt.text})[0];  // once per prompt
  GuidedDenoiser denoiser(model.denoiser, diffusion_, settings_.guidance_scale);
  // A prompt longer than the trained length: consecutive windows of the same text, each continued
  // from the canvas exactly as a new prompt would be (segment_windows.h).
  const std::vector<int> windows = window_lengths(n, model.max_frames);
  int done = 0;
  const int total = reverse_->num_steps() * int(windows.size());
  SegmentJoin join;  // the join with the previous prompt: its first window's
  int first_changed_frame = 0;
  for (size_t w = 0; w < windows.size(); ++w) {
    const bool first_of_session = index == 0 && w == 0;
    ContinuationOptions options;
    options.use_past = settings_.sampler != "independent";
    options.inpaint_frames = first_of_session ? 0 : settings_.inpaint_frames;
    options.revise_frames = first_of_session ? 0 : settings_.revise_frames;
    Continuation c = continue_canvas(denoiser, *reverse_, canvas, text_emb, windows[w], options, noise_, [&] {
      if (on_step) on_step(++done, total);
    });
    if (w == 0) {
      first_changed_frame = c.first_changed_frame;
      join.inpainted_frames = options.inpaint_frames;
      join.revised_frames = options.revise_frames;
      if (c.known_frames.defined())
        join.max_abs_difference = (c.inpainted_prefix - c.known_frames).abs().max().item<double>();
    }
    canvas = c.canvas;
  }

  std::vector<Prompt> prompts;
  std::vector<int> n_frames;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    prompts = prompts_, n_frames = n_frames_;
  }
  prompts.push_back(prompt);
  n_frames.push_back(n);
  GeneratedMotion motion = motion_from_canvas(model, canvas, prompts, n_frames);
  std::lock_guard<std::mutex> lock(mutex_);
  canvas_ = canvas;
  prompts_ = std::move(prompts);
  n_frames_ = std::move(n_frames);
  joins_.push_back(join);
  motion_ = std::move(motion);
  return first_changed_frame;
}

nlohmann::json StreamSession::document(int from_frame) const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json j = motion_json(motion_);
  from_frame = std::clamp(from_frame, 0, motion_.motion.n_frames);
  auto& joints = j["joints"];
  joints.erase(joints.begin(), joints.begin() + from_frame);
  j["joints_from"] = from_frame;
  for (size_t i = 0; i < joins_.size(); ++i) {
    j["segments"][i]["join"] = {{"inpainted_frames", joins_[i].inpainted_frames},
                                {"max_abs_difference", joins_[i].max_abs_difference},
                                {"revised_frames", joins_[i].revised_frames}};
  }
  j["id"] = id_;
  j["sampler"] = settings_.sampler;
  j["steps"] = settings_.steps;
  j["ddim"] = settings_.ddim;
  j["guidance"] = settings_.guidance_scale;
  j["seed"] = settings_.seed;
  j["inpaint_frames"] = settings_.inpaint_frames;
  j["revise_frames"] = settings_.revise_frames;
  return j;
}

std::string StreamSession::download(const MotionFormat& format) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (motion_.motion.n_frames == 0) throw HttpError(409, "session " + id_ + " has no motion yet: add a prompt first");
  return format.format(motion_);
}

bool StreamSession::try_begin() {
  bool expected = false;
  return busy_.compare_exchange_strong(expected, true);
}

void StreamSession::end() {
  touch();
  busy_ = false;
}

void StreamSession::touch() {
  std::lock_guard<std::mutex> lock(mutex_);
  last_used_ = std::chrono::steady_clock::now();
}

double StreamSession::idle_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_used_).count();
}

std::shared_ptr<StreamSession> SessionStore::create(SessionSettings settings, const MotionModel& model) {
  expire_idle();
  std::lock_guard<std::mutex> lock(mutex_);
  if (sessions_.size() >= size_t(limits_.max_sessions))
    throw HttpError(429, "too many open sessions (" + std::to_string(limits_.max_sessions) +
                             "); delete one or wait for idle ones to expire");
  auto s = std::make_shared<StreamSession>(random_session_id(), settings, model);
  sessions_.push_back(s);
  return s;
}

std::shared_ptr<StreamSession> SessionStore::get(const std::string& id) {
  expire_idle();
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& s : sessions_) {
    if (s->id() == id) {
      s->touch();
      return s;
    }
  }
  throw HttpError(404, "unknown or expired session '" + id + "'");
}

bool SessionStore::remove(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = std::find_if(sessions_.begin(), sessions_.end(), [&](auto& s) { return s->id() == id; });
  if (it == sessions_.end()) return false;
  (*it)->events().close();
  sessions_.erase(it);
  return true;
}

void SessionStore::expire_idle() {
  std::lock_guard<std::mutex> lock(mutex_);
  auto idle = [&](const std::shared_ptr<StreamSession>& s) {
    return !s->busy() && s->idle_seconds() > limits_.session_idle_seconds;
  };
  std::vector<std::shared_ptr<StreamSession>> kept;
  for (auto& s : sessions_) {
    if (idle(s)) {
      s->events().close();  // its event streams end
    } else {
      kept.push_back(s);
    }
  }
  sessions_.swap(kept);
}

void SessionStore::close_all() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& s : sessions_) s->events().close();
}

size_t SessionStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sessions_.size();
}

}  // namespace pcmdm
