// An MP4 (H.264, yuv420p) made by Debian's ffmpeg, fed raw RGB24 pictures through a pipe. The
// video is written under a temporary name and renamed when ffmpeg has finished, so a failed or
// interrupted render leaves no torn file. The caller ignores SIGPIPE (app/render does), so that an
// ffmpeg that stops early is an OutputError rather than the end of the process.
#pragma once

#include "hydrolink/render/picture.hpp"

#include <sys/types.h>

#include <filesystem>

namespace hydrolink::render {

class VideoEncoder {
 public:
  // Width and height even (yuv420p halves the chroma); throws io::OutputError when ffmpeg
  // cannot be started.
  VideoEncoder(const std::filesystem::path &file, int width, int height, double fps);
  ~VideoEncoder();  // without finish(): stops ffmpeg, removes the temporary file
  VideoEncoder(const VideoEncoder &) = delete;
  VideoEncoder &operator=(const VideoEncoder &) = delete;

  void add(const Picture &picture);
  void finish();  // waits for ffmpeg and moves the video into place

 private:
  void close_pipe();
  int wait_for_ffmpeg();

  std::filesystem::path file_, partial_;
  int width_, height_;
  int pipe_ = -1;
  pid_t pid_ = -1;
};

}  // namespace hydrolink::render
