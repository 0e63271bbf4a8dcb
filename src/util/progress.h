#pragma once
// Progress with an ETA for long-running commands, on stderr. On a terminal it redraws one line;
// elsewhere (CI, logs) it prints a line at most every few seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace pcmdm {

class Progress {
 public:
  Progress(std::string label, int64_t total, bool enabled = true);
  void update(int64_t done, const std::string& extra = "");
  void finish(const std::string& extra = "");

 private:
  std::string label_;
  int64_t total_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

std::string format_duration(double seconds);  // "1h02m", "3m05s", "12.3s"

}  // namespace pcmdm
