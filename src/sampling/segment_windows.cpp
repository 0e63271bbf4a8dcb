#include "sampling/segment_windows.h"

#include "util/error.h"

namespace pcmdm {

std::vector<int> window_lengths(int n_frames, int max_frames) {
  if (n_frames < 1 || max_frames < 1) fail_internal("window_lengths: frame counts must be positive");
  const int windows = (n_frames + max_frames - 1) / max_frames;
  std::vector<int> lengths(windows, n_frames / windows);
  for (int i = 0; i < n_frames % windows; ++i) ++lengths[i];
  return lengths;
}

}  // namespace pcmdm
