#pragma once
// What one `pcmdm serve` accepts, so that no request can exhaust the machine. Every limit is
// answered with a 4xx JSON error naming it (docs/SERVE.md lists them).
#include <cstddef>

namespace pcmdm {

struct ServeLimits {
  size_t max_body_bytes = 64 * 1024;    // 413 beyond
  size_t max_prompt_chars = 300;
  int max_prompts_per_request = 16;     // POST /api/generate
  int max_segments_per_session = 64;
  int max_sessions = 64;                // 429 beyond (after expiring idle ones)
  double session_idle_seconds = 1800;   // a session untouched this long is dropped
  int max_running_jobs = 1;             // generations at once: they share the same cores
  int max_queued_jobs = 4;              // waiting for a turn; 503 beyond
  int max_event_streams = 16;           // open GET .../events connections, all sessions; 503 beyond
  int min_steps = 1, max_steps = 1000;  // diffusion steps per request
  int default_steps = 20;               // respaced; scored best on the shipped model (docs/PERFORMANCE.md)
  int max_inpaint_frames = 10;
  int max_transition_frames = 30;
};

}  // namespace pcmdm
