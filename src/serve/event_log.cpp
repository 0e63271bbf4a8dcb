#include "serve/event_log.h"

namespace pcmdm {

void EventLog::publish(const std::string& name, const std::string& data) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back({++last_seq_, name, data});
    while (events_.size() > capacity_) events_.pop_front();
  }
  changed_.notify_all();
}

Event EventLog::next(uint64_t after, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || last_seq_ > after; });
  if (closed_ || last_seq_ <= after) return {};
  for (const auto& e : events_)
    if (e.seq > after) return e;
  return {};
}

void EventLog::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventLog::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

uint64_t EventLog::last_seq() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_seq_;
}

std::string format_sse(const Event& e) {
  return "id: " + std::to_string(e.seq) + "\nevent: " + e.name + "\ndata: " + e.data + "\n\n";
}

}  // namespace pcmdm
