#include "views/movie_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"

namespace bedlab::views {

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    if (d.empty()) continue;
    const std::string exe = d + "/ffmpeg";
    if (::access(exe.c_str(), X_OK) == 0) return exe;
  }
  return {};
}

MovieEncoder::MovieEncoder(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string exe = find_ffmpeg();
  if (exe.empty())
    throw InputError("ffmpeg", "the ffmpeg program is not installed (apt-get install --no-install-recommends ffmpeg, "
                               "or bash scripts/setup.sh)");
  if (width < 2 || height < 2) throw InputError("movie", "frame size must be at least 2x2 pixels");
  if (!(fps > 0 && fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);

  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args = {exe, "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-framerate", rate,
                                   "-i", "-",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v", "libx264", "-preset", "veryfast", "-crf", "20",
                                   "-pix_fmt", "yuv420p", "-movflags", "+faststart", path};
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("movie: pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("movie: fork: ") + std::strerror(errno));
  }
  if (pid == 0) {  // child: stdin from the pipe, stdout to /dev/null, stderr kept
    ::dup2(fds[0], 0);
    ::close(fds[0]);
    ::close(fds[1]);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fds[0]);
  pipe_fd_ = fds[1];
  pid_ = pid;
  ::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg shows as a write error, not a killed process
}

MovieEncoder::~MovieEncoder() {
  if (pid_ < 0) return;
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

void MovieEncoder::add_frame(const std::vector<unsigned char>& rgb) {
  if (pid_ < 0) throw std::runtime_error("movie: encoder already finished");
  if (rgb.size() != std::size_t(width_) * std::size_t(height_) * 3)
    throw std::runtime_error("movie: frame of " + std::to_string(rgb.size()) + " bytes, expected " +
                             std::to_string(std::size_t(width_) * height_ * 3));
  const unsigned char* p = rgb.data();
  std::size_t left = rgb.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("movie: ffmpeg stopped reading frames (see its message above)");
    p += n;
    left -= std::size_t(n);
  }
  ++frames_;
}

void MovieEncoder::finish() {
  if (pid_ < 0) return;
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("movie: ffmpeg failed writing " + path_ + " (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  if (frames_ == 0) throw std::runtime_error("movie: no frames were given for " + path_);
}

}  // namespace bedlab::views
