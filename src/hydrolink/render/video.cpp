#include "hydrolink/render/video.hpp"

#include "hydrolink/io/output_error.hpp"

#include <fmt/format.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

extern char **environ;

namespace hydrolink::render {

VideoEncoder::VideoEncoder(const std::filesystem::path &file, int width, int height, double fps)
    : file_(file), partial_(file.string() + ".tmp"), width_(width), height_(height) {
  int fds[2];
  if (::pipe(fds) != 0) throw io::OutputError(fmt::format("pipe: {}", std::strerror(errno)));
  const std::vector<std::string> args{"ffmpeg",
                                      "-hide_banner",
                                      "-loglevel",
                                      "error",
                                      "-y",
                                      "-f",
                                      "rawvideo",
                                      "-pix_fmt",
                                      "rgb24",
                                      "-s",
                                      fmt::format("{}x{}", width, height),
                                      "-framerate",
                                      fmt::format("{:.9g}", fps),
                                      "-i",
                                      "-",
                                      "-c:v",
                                      "libx264",
                                      "-pix_fmt",
                                      "yuv420p",
                                      "-crf",
                                      "20",
                                      "-movflags",
                                      "+faststart",
                                      "-f",
                                      "mp4",
                                      partial_.string()};
  std::vector<char *> argv;
  for (const std::string &a : args) argv.push_back(const_cast<char *>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  const int spawned = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw io::OutputError(fmt::format("cannot start ffmpeg ({}); it is Debian's package ffmpeg",
                                      std::strerror(spawned)));
  }
  pipe_ = fds[1];
}

VideoEncoder::~VideoEncoder() {
  if (pid_ < 0) return;
  close_pipe();
  wait_for_ffmpeg();
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
}

void VideoEncoder::add(const Picture &picture) {
  if (picture.width() != width_ || picture.height() != height_)
    throw io::OutputError(fmt::format("{}: picture {}x{} in a {}x{} video", file_.string(),
                                      picture.width(), picture.height(), width_, height_));
  const std::vector<std::uint8_t> bytes = picture.rgb24();
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(pipe_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw io::OutputError(
          fmt::format("{}: ffmpeg stopped reading ({})", file_.string(), std::strerror(errno)));
    done += std::size_t(n);
  }
}

void VideoEncoder::finish() {
  close_pipe();
  const int status = wait_for_ffmpeg();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw io::OutputError(fmt::format("{}: ffmpeg failed (status {})", file_.string(), status));
  }
  std::error_code error;
  std::filesystem::rename(partial_, file_, error);
  if (error) throw io::OutputError(fmt::format("{}: {}", file_.string(), error.message()));
}

void VideoEncoder::close_pipe() {
  if (pipe_ >= 0) ::close(pipe_);
  pipe_ = -1;
}

int VideoEncoder::wait_for_ffmpeg() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return status;
}

}  // namespace hydrolink::render
