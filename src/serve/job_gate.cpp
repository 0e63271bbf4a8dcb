#include "serve/job_gate.h"

#include <algorithm>

namespace pcmdm {

JobGate::JobGate(int running, int queued) : max_running_(std::max(1, running)), max_queued_(std::max(0, queued)) {}

std::unique_ptr<JobGate::Ticket> JobGate::try_admit() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (admitted_ >= max_running_ + max_queued_) return nullptr;
  ++admitted_;
  return std::make_unique<Ticket>(*this);
}

void JobGate::Ticket::wait_turn() {
  std::unique_lock<std::mutex> lock(gate_.mutex_);
  gate_.turn_.wait(lock, [&] { return gate_.running_ < gate_.max_running_; });
  ++gate_.running_;
  running_ = true;
}

bool JobGate::Ticket::wait_turn_for(std::chrono::milliseconds limit) {
  std::unique_lock<std::mutex> lock(gate_.mutex_);
  if (!gate_.turn_.wait_for(lock, limit, [&] { return gate_.running_ < gate_.max_running_; })) return false;
  ++gate_.running_;
  running_ = true;
  return true;
}

JobGate::Ticket::~Ticket() {
  {
    std::lock_guard<std::mutex> lock(gate_.mutex_);
    --gate_.admitted_;
    if (running_) --gate_.running_;
  }
  gate_.turn_.notify_all();
}

int JobGate::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

int JobGate::waiting() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return admitted_ - running_;
}

}  // namespace pcmdm
