// `hydrolink render`: draws the frames of a finished (or running) run's output directory,
// listed in DIR/frames.csv, into PNG files and/or an MP4. Without a camera it frames where the
// fluid and the moving links go over the chosen frames, or follows a link; without a range the
// colour map spans the quantity's 1st to 99th percentile over them (speed from 0). Frames are drawn
// in parallel, one per thread, and written in order; the pictures do not depend on the thread
// count.
#pragma once

#include "hydrolink/render/frame.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

namespace hydrolink::render {

struct RenderOptions {
  std::filesystem::path dir;
  std::optional<std::filesystem::path> mp4;      // the video, or none
  std::optional<std::filesystem::path> png_dir;  // frame_NNNNNN.png, or none
  int width = 1280, height = 720;
  std::optional<Camera> camera;
  // "model::link" of bodies.csv: the camera moves with the link's centre of mass, looking at it
  // from a fixed offset (the camera's eye minus its target, or one fitted to the moving links).
  std::optional<std::string> follow;
  double fov_degrees = 40.0;
  ColorBy color_by = ColorBy::speed;
  std::optional<std::pair<double, double>> range;
  int first = 0;  // frame numbers of frames.csv
  int last = -1;  // -1: the last frame
  int every = 1;
  std::optional<double> particle_radius;  // default: the one the fluid frames give
  std::optional<double> fps;  // default: the frames' own rate, so the video plays in real time
  bool progress = false;
};

struct RenderTotals {
  int frames = 0;
  double seconds = 0.0;
  Camera camera;  // of the last frame drawn
  double lo = 0.0, hi = 0.0;
};

// Throws InputError for a directory that is not a run's output or for bad options, and
// io::OutputError when a picture or the video cannot be written.
RenderTotals render_run(const RenderOptions &options);

// The default view direction (from the eye towards the target): from the front left, above.
inline const Vec3 kDefaultViewDirection{-0.45, 1.0, -0.55};

}  // namespace hydrolink::render
