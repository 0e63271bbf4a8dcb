#pragma once
// Bounded concurrency for generation jobs: at most `running` at once, at most `queued` more
// waiting for a turn; anything beyond is refused at once (the server answers 503), so a burst of
// requests can neither pile up threads nor starve the cores the running job needs.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

namespace pcmdm {

class JobGate {
 public:
  JobGate(int running, int queued);

  // Holds a place in the gate until destroyed.
  class Ticket {
   public:
    explicit Ticket(JobGate& gate) : gate_(gate) {}
    ~Ticket();
    Ticket(const Ticket&) = delete;
    Ticket& operator=(const Ticket&) = delete;
    // Blocks until this job may run.
    void wait_turn();
    // Waits at most `limit` for the turn; false (and no turn) when it did not come.
    bool wait_turn_for(std::chrono::milliseconds limit);

   private:
    JobGate& gate_;
    bool running_ = false;
  };

  std::unique_ptr<Ticket> try_admit();  // nullptr when running + queued places are all taken
  int running() const;
  int waiting() const;

 private:
  const int max_running_, max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable turn_;
  int running_ = 0, admitted_ = 0;
};

}  // namespace pcmdm
