#pragma once
// A session's progress events for server-sent events (GET /api/sessions/{id}/events): a bounded
// log with sequence numbers that any number of listeners follow at their own pace.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>

namespace pcmdm {

struct Event {
  uint64_t seq = 0;
  std::string name;  // "queued", "progress", "segment", "error"
  std::string data;  // one line of JSON
};

class EventLog {
 public:
  explicit EventLog(size_t capacity = 256) : capacity_(capacity) {}
  void publish(const std::string& name, const std::string& data);
  // Waits up to `timeout` for an event after `after` and returns the oldest such event still kept
  // (seq = 0 when none came, or the log was closed).
  Event next(uint64_t after, std::chrono::milliseconds timeout);
  void close();  // wakes every listener; next() returns at once from now on
  bool closed() const;
  uint64_t last_seq() const;

 private:
  size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Event> events_;
  uint64_t last_seq_ = 0;
  bool closed_ = false;
};

// "event: <name>\ndata: <data>\n\n", the text/event-stream framing.
std::string format_sse(const Event& e);

}  // namespace pcmdm
