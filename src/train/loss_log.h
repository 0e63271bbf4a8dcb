#pragma once
// The loss log of a run: RUN_DIR/loss.csv (one line per step) and the curve RUN_DIR/loss.png.
//   step,loss,lr,seconds,grad_norm
// `seconds` is training wall time since the run started (over all sessions); grad_norm is the
// global L2 norm of the gradient before clipping.
#include <cstdint>
#include <string>
#include <vector>

namespace pcmdm {

struct LossRecord {
  int64_t step = 0;
  double loss = 0, lr = 0, seconds = 0, grad_norm = 0;
};

std::string loss_csv_header();  // "step,loss,lr,seconds,grad_norm\n"
std::string format_loss_line(const LossRecord& r);
// Parses loss.csv text; lines that do not parse (e.g. a torn last line) end the log there.
std::vector<LossRecord> parse_loss_csv(const std::string& text);
// The log of a run as far as step `last_step` (later lines belong to steps being redone).
std::vector<LossRecord> read_loss_log(const std::string& path, int64_t last_step);
void write_loss_log(const std::string& path, const std::vector<LossRecord>& records);  // atomic

// A PNG of the loss against the step on a log axis: every step faint, a running mean bold.
void plot_loss_curve(const std::vector<LossRecord>& records, const std::string& png_path,
                     const std::string& title);

}  // namespace pcmdm
