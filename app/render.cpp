#include "render.hpp"

#include "hydrolink/driver/progress.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/render/render_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <csignal>

namespace hydrolink::app {

CLI::App *add_render_command(CLI::App &app, RenderArgs &a) {
  CLI::App *cmd = app.add_subcommand(
      "render", "Draw a run's frames (DIR/frames.csv) into PNG files or an MP4, on the CPU");
  cmd->add_option("dir", a.dir, "Output directory of `hydrolink run`")->required();
  cmd->add_option("--out", a.out, "MP4 video to write (H.264, through ffmpeg)");
  cmd->add_option("--png", a.png, "Directory for one PNG per frame (frame_NNNNNN.png)");
  cmd->add_option("--width", a.width, "Picture width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--height", a.height, "Picture height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--camera", a.camera,
                  "Eye and target, world coordinates: EX EY EZ TX TY TZ (default: framing the "
                  "fluid and the moving links from the front left, above)")
      ->expected(6);
  cmd->add_option("--follow", a.follow,
                  "MODEL::LINK to keep in the middle: the camera moves with it (at the offset "
                  "--camera gives, else one fitted to the moving links)");
  cmd->add_option("--fov", a.fov, "Vertical field of view in degrees")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 170.0));
  cmd->add_option("--color-by", a.color_by, "speed, pressure, density or phase")
      ->capture_default_str();
  cmd->add_option("--range", a.range,
                  "LO HI of the colour map (default: the 1st to 99th percentile over the frames; "
                  "speed from 0)")
      ->expected(2);
  cmd->add_option("--first", a.first, "First frame number")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--last", a.last, "Last frame number (default: the last)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--every", a.every, "Every this many frames")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fps", a.fps, "Video frame rate (default: real time)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--radius", a.radius, "Particle radius in m (default: from the frames)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", a.threads, "Frames drawn at once (default: all cores)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", a.quiet, "No progress line, no closing summary line");
  return cmd;
}

int render_command(const RenderArgs &a) {
  if (a.threads > 0) omp_set_num_threads(a.threads);
  render::RenderOptions o;
  o.dir = a.dir;
  if (!a.out.empty()) o.mp4 = a.out;
  if (!a.png.empty()) o.png_dir = a.png;
  o.width = a.width;
  o.height = a.height;
  if (!a.camera.empty())
    o.camera = render::Camera{
        {a.camera[0], a.camera[1], a.camera[2]}, {a.camera[3], a.camera[4], a.camera[5]}, a.fov};
  if (o.camera && (o.camera->target - o.camera->eye).norm() < 1e-9)
    throw InputError("--camera: the eye and the target are the same point");
  if (!a.follow.empty()) o.follow = a.follow;
  o.fov_degrees = a.fov;
  o.color_by = render::color_by_from_name(a.color_by);
  if (!a.range.empty()) {
    if (!(a.range[1] > a.range[0])) throw InputError("--range LO HI: needs HI > LO");
    o.range = {{a.range[0], a.range[1]}};
  }
  o.first = a.first;
  o.last = a.last;
  o.every = a.every;
  if (a.fps > 0.0) o.fps = a.fps;
  if (a.radius > 0.0) o.particle_radius = a.radius;
  o.progress = !a.quiet && driver::Progress::stderr_is_terminal();
  std::signal(SIGPIPE, SIG_IGN);  // an ffmpeg that stops early is an error, not our end
  const render::RenderTotals t = render::render_run(o);
  if (!a.quiet)
    fmt::print(
        "{} frames in {:.3g} s ({:.3g} s per frame at {}x{}), camera (last frame) {:.4g} {:.4g} "
        "{:.4g} "
        "-> {:.4g} {:.4g} {:.4g}\n",
        t.frames, t.seconds, t.seconds / t.frames, a.width, a.height, t.camera.eye.x(),
        t.camera.eye.y(), t.camera.eye.z(), t.camera.target.x(), t.camera.target.y(),
        t.camera.target.z());
  return 0;
}

}  // namespace hydrolink::app
