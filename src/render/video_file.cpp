#include "render/video_file.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "util/error.h"

namespace pcmdm::render {

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

bool ffmpeg_available() { return !find_on_path("ffmpeg").empty(); }

static std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, double fps)
    : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())), width_(width), height_(height) {
  const std::string ffmpeg = find_on_path("ffmpeg");
  check_input(!ffmpeg.empty(), path,
              "writing .mp4 needs the ffmpeg program on PATH (apt-get install ffmpeg); "
              "motion.gif and motion.png need nothing extra");
  if (width % 2 || height % 2) fail_internal("Mp4Writer: width and height must be even");
  std::ostringstream cmd;
  cmd << shell_quote(ffmpeg) << " -loglevel error -nostdin -y -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height
      << " -r " << fps << " -i - -c:v libx264 -preset veryfast -pix_fmt yuv420p -crf 20 -movflags +faststart -f mp4 "
      << shell_quote(tmp_);
  std::signal(SIGPIPE, SIG_IGN);  // an ffmpeg that dies must give a write error, not kill us
  pipe_ = ::popen(cmd.str().c_str(), "w");
  check_input(pipe_ != nullptr, path, "could not start ffmpeg");
}

Mp4Writer::~Mp4Writer() {
  if (pipe_) {
    ::pclose(pipe_);
    std::remove(tmp_.c_str());
  }
}

void Mp4Writer::add_frame(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) fail_internal("Mp4Writer: frame size changed");
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    fail_input(path_, "ffmpeg stopped accepting frames");
}

void Mp4Writer::finish() {
  int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(tmp_.c_str());
    fail_input(path_, "ffmpeg failed to encode the video (exit status " +
                          std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    fail_input(path_, "could not move the encoded video into place");
  }
}

}  // namespace pcmdm::render
