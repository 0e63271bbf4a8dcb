#include "render/render.h"

#include <cctype>
#include <filesystem>

#include "io/npy.h"
#include "render/bvh_input.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm::render {

namespace fs = std::filesystem;

static std::string joints_path(const std::string& path) {
  std::error_code ec;
  check_input(fs::exists(path, ec), path, "no such file or directory");
  if (!fs::is_directory(path, ec)) return path;
  const std::string joints = (fs::path(path) / "joints.npy").string();
  check_input(fs::exists(joints, ec), path,
              "no joints.npy in this folder (expected an OUT_DIR of 'pcmdm generate' or a joints.npy file)");
  return joints;
}

bool is_bvh_path(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".bvh";
}

std::string default_output_name(const std::string& path) {
  return is_bvh_path(path) ? fs::path(path).stem().string() : "motion";
}

std::string default_output_dir(const std::string& path) {
  if (is_bvh_path(path)) return ".";
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  std::string parent = fs::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

RenderInput load_render_input(const std::string& path) {
  if (is_bvh_path(path)) {
    std::error_code ec;
    check_input(fs::is_regular_file(path, ec), path, "no such BVH file");
    return render_input_from_bvh(path);
  }
  const std::string joints = joints_path(path);
  NpyArray a = read_npy(joints);
  RenderInput in = render_input_from_array(a.shape, a.as_float(), joints);
  const std::string segments = (fs::path(default_output_dir(path)) / "segments.json").string();
  if (file_exists(segments)) {
    apply_segments_json(read_file(segments), segments, in);
    in.validate(segments);
  }
  return in;
}

RenderReport render_generation_outputs(const std::string& out_dir, const RenderOptions& opt) {
  return render_outputs(out_dir, load_render_input(out_dir), opt);
}

}  // namespace pcmdm::render
