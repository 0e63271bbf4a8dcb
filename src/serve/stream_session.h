#pragma once
// One interactive stream: the canvas of normalised features grows by one segment per prompt,
// each conditioned on the motion so far (serve/segment_continuation.h). The joints of the whole
// motion are re-derived from the canvas after every append.
#include <torch/torch.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "diffusion/gaussian_diffusion.h"
#include "export/motion_files.h"
#include "model/motion_model.h"
#include "sampling/noise.h"
#include "sampling/reverse_process.h"
#include "sampling/stream_generator.h"
#include "serve/api_requests.h"
#include "serve/event_log.h"
#include "serve/segment_continuation.h"
#include "serve/serve_limits.h"

namespace pcmdm {

struct SegmentJoin {
  int inpainted_frames = 0;       // k
  double max_abs_difference = 0;  // |inpainted prefix - known frames|, normalised units (Eq. 8: 0)
  int revised_frames = 0;         // r frames of the previous segment revised by this one
};

class StreamSession {
 public:
  StreamSession(std::string id, SessionSettings settings, const MotionModel& model);

  const std::string& id() const { return id_; }
  const SessionSettings& settings() const { return settings_; }
  int n_segments() const;
  int n_frames() const;

  // Checks that `prompt` may be appended (segment limit, length, window size): BadInput if not.
  // Returns the segment's frame count.
  int check_append(const MotionModel& model, const Prompt& prompt, const ServeLimits& limits) const;
  // Generates and appends one segment (the caller holds a generation turn and the busy flag).
  // Returns the first frame whose joints changed.
  int append(MotionModel& model, const Prompt& prompt, const std::function<void(int, int)>& on_step);

  // {"id", settings..., motion_json(...) with joints of frames [from_frame, T), "joints_from"}.
  nlohmann::json document(int from_frame = 0) const;
  std::string download(const MotionFormat& format) const;  // 409 before the first prompt

  // One append at a time per session (409 otherwise).
  bool try_begin();
  void end();
  bool busy() const { return busy_; }

  void touch();
  double idle_seconds() const;
  EventLog& events() { return events_; }

 private:
  std::string id_;
  SessionSettings settings_;
  GaussianDiffusion diffusion_;
  std::unique_ptr<ReverseProcess> reverse_;
  NoiseSource noise_;         // one stream of draws for the whole session, as a sampler over the stream
  mutable std::mutex mutex_;  // guards everything below
  torch::Tensor canvas_;      // [T, D] normalised features
  std::vector<Prompt> prompts_;
  std::vector<int> n_frames_;
  std::vector<SegmentJoin> joins_;
  GeneratedMotion motion_;  // derived from canvas_
  std::chrono::steady_clock::time_point last_used_;
  std::atomic<bool> busy_{false};
  EventLog events_;
};

class SessionStore {
 public:
  explicit SessionStore(const ServeLimits& limits) : limits_(limits) {}
  // 429 (HttpError) when max_sessions are open after expiring idle ones.
  std::shared_ptr<StreamSession> create(SessionSettings settings, const MotionModel& model);
  // 404 (HttpError) when unknown or expired; marks the session used.
  std::shared_ptr<StreamSession> get(const std::string& id);
  bool remove(const std::string& id);
  void expire_idle();
  void close_all();
  size_t size() const;

 private:
  ServeLimits limits_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<StreamSession>> sessions_;
};

std::string random_session_id();

}  // namespace pcmdm
