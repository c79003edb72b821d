// `hydrolink render DIR`: pictures and videos of a run's output (src/hydrolink/render/).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace hydrolink::app {

struct RenderArgs {
  std::string dir, out, png, follow, color_by = "speed";
  int width = 1280, height = 720, first = 0, last = -1, every = 1, threads = 0;
  std::vector<double> camera, range;
  double fov = 40.0, radius = 0.0, fps = 0.0;
  bool quiet = false;
};

CLI::App *add_render_command(CLI::App &app, RenderArgs &args);
int render_command(const RenderArgs &args);

}  // namespace hydrolink::app
