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

// The validation measures of one step (RUN_DIR/val.csv, train/trainer.h): on a fixed set of
// validation pairs, with fixed noise, at fixed noise levels, without dropout or text dropout.
//   step,x0_mse,x0_mse_t<k>...,joint_error_m,velocity_error_m,seconds
// x0_mse: Eq. 7 averaged over the levels; joint_error_m: mean joint position error (metres, root
// relative) and velocity_error_m: mean joint velocity error (metres per frame) of x0_hat.
struct ValidationRecord {
  int64_t step = 0;
  double x0_mse = 0;
  std::vector<double> x0_mse_per_level;
  double joint_error = 0, velocity_error = 0;
  double seconds = 0;
};
std::string format_validation_csv(const std::vector<ValidationRecord>& records, const std::vector<int>& levels);
std::vector<ValidationRecord> parse_validation_csv(const std::string& text, int64_t last_step);
// The validation curve beside the loss curve (RUN_DIR/val.png).
void plot_validation_curve(const std::vector<ValidationRecord>& records, const std::string& png_path,
                           const std::string& title);

// A PNG of the loss against the step on a log axis: every step faint, a running mean bold.
void plot_loss_curve(const std::vector<LossRecord>& records, const std::string& png_path, const std::string& title);

}  // namespace pcmdm
