#include "io/amass.h"

#include <cmath>

#include "util/error.h"

namespace pcmdm {

namespace {

constexpr int kBodyJoints = 22;

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

const NpyArray& require(const std::map<std::string, NpyArray>& arrays, const std::string& where,
                        const std::string& name) {
  auto it = arrays.find(name);
  check_input(it != arrays.end(), where, "missing array '" + name + "' (not an AMASS motion file?)");
  check_input(it->second.dtype == NpyDtype::Float32 || it->second.dtype == NpyDtype::Float64, where,
              "array '" + name + "' must hold floating-point numbers");
  return it->second;
}

std::vector<double> finite_values(const NpyArray& a, const std::string& where, const std::string& name) {
  std::vector<double> v = a.as_double();
  for (double x : v) check_input(std::isfinite(x), where, "array '" + name + "' holds a NaN or infinite value");
  return v;
}

double frame_rate(const std::map<std::string, NpyArray>& arrays, const std::string& where) {
  const std::string name = arrays.count("mocap_framerate") ? "mocap_framerate" : "mocap_frame_rate";
  check_input(arrays.count(name), where, "missing array 'mocap_framerate' (or 'mocap_frame_rate')");
  const NpyArray& a = require(arrays, where, name);
  check_input(a.size() == 1, where, "'" + name + "' has shape " + shape_text(a.shape) + ", expected one number");
  const double fps = a.as_double()[0];
  check_input(std::isfinite(fps) && fps > 0, where, "'" + name + "' is " + std::to_string(fps) + ", expected > 0");
  return fps;
}

}  // namespace

AmassMotion parse_amass(const std::map<std::string, NpyArray>& arrays, const std::string& where, double target_fps) {
  const NpyArray& poses = require(arrays, where, "poses");
  const NpyArray& trans = require(arrays, where, "trans");
  check_input(
      poses.shape.size() == 2 && poses.shape[0] > 0 && poses.shape[1] >= 3 * kBodyJoints && poses.shape[1] % 3 == 0,
      where, "'poses' has shape " + shape_text(poses.shape) + ", expected (T, 66 or more axis-angle values)");
  const int64_t frames = poses.shape[0];
  check_input(trans.shape == std::vector<int64_t>{frames, 3}, where,
              "'trans' has shape " + shape_text(trans.shape) + ", expected (" + std::to_string(frames) + ", 3)");
  check_input(frames < (int64_t(1) << 31), where, "too many frames");

  AmassMotion out;
  out.skeleton = Skeleton::smpl_neutral();
  out.source_fps = frame_rate(arrays, where);
  const std::vector<double> p = finite_values(poses, where, "poses");
  const std::vector<double> t = finite_values(trans, where, "trans");
  const int64_t stride = poses.shape[1];
  Motion& m = out.motion;
  m.resize(int(frames), kBodyJoints);
  m.fps = out.source_fps;
  for (int f = 0; f < m.n_frames; ++f) {
    m.root_positions[f] = {t[3 * f], t[3 * f + 1], t[3 * f + 2]};
    for (int j = 0; j < kBodyJoints; ++j) {
      const double* aa = &p[size_t(f) * stride + 3 * j];
      m.rotation(f, j) = axis_angle_to_matrix({aa[0], aa[1], aa[2]});
    }
  }
  if (target_fps > 0) m = resample(m, target_fps);
  return out;
}

AmassMotion read_amass(const std::string& path, double target_fps) {
  return parse_amass(read_npz(path), path, target_fps);
}

}  // namespace pcmdm
