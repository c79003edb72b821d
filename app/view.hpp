// `hydrolink view DIR`: plays a run's output in the browser (src/hydrolink/view/, web/).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace hydrolink::app {

struct ViewArgs {
  std::string dir, host = "127.0.0.1";
  int port = 8090;
};

CLI::App *add_view_command(CLI::App &app, ViewArgs &args);
// Serves until SIGINT or SIGTERM; returns the exit code.
int view_command(const ViewArgs &args);

}  // namespace hydrolink::app
