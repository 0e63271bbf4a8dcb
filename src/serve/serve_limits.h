#pragma once
// What one `pcmdm serve` accepts, so that no request can exhaust the machine. Every limit is
// answered with a 4xx or 503 JSON error naming it (docs/SERVE.md lists them).
#include <cstddef>

namespace pcmdm {

struct ServeLimits {
  size_t max_body_bytes = 64 * 1024;  // 413 beyond
  size_t max_prompt_chars = 300;
  int max_prompts_per_request = 16;  // POST /api/generate
  int max_segments_per_session = 64;
  double max_prompt_seconds = 600;      // one prompt; longer than the trained length = several windows
  int max_sessions = 64;                // 429 beyond (after expiring idle ones)
  double session_idle_seconds = 1800;   // a session untouched this long is dropped
  int max_running_jobs = 1;             // generations at once: they share the same cores
  int max_queued_jobs = 4;              // waiting for a turn; 503 beyond
  double max_queue_wait_seconds = 2;    // a queued job that gets no turn this long: 503
  int max_event_streams = 16;           // open GET .../events connections, all sessions; 503 beyond
  int min_steps = 1, max_steps = 1000;  // diffusion steps per request
  int default_steps = 20;               // respaced; scored best on the shipped model (docs/PERFORMANCE.md)
  int max_inpaint_frames = 10;
  int max_transition_frames = 30;

  // Connections (serve/http_front_door.h): every request is read in full before a worker sees it.
  int http_workers = 0;                 // threads answering requests; 0: 8 + event streams + running + queued jobs
  int max_waiting_requests = 256;       // complete requests waiting for a free worker; 503 beyond
  int max_connections = 1024;           // open connections; 503 at once beyond
  double request_timeout_seconds = 10;  // from a request's first byte to its last; 408 beyond
  double idle_connection_seconds = 5;   // a connection waiting for its next request is closed after this
  int retry_after_seconds = 1;          // the Retry-After header of every 503
};

}  // namespace pcmdm
