// `hydrolink view DIR`: plays a run's output in the browser; `hydrolink run --view`: watches the
// run live (src/hydrolink/view/, web/).
#pragma once

#include "hydrolink/io/live_sink.hpp"
#include "hydrolink/scene/world_config.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace hydrolink::app {

inline constexpr int kDefaultViewPort = 8090;

struct ViewArgs {
  std::string dir, host = "127.0.0.1";
  int port = kDefaultViewPort;
};

CLI::App *add_view_command(CLI::App &app, ViewArgs &args);
// Serves until SIGINT or SIGTERM; returns the exit code.
int view_command(const ViewArgs &args);

// Starts the live viewer of a run and prints its address. Throws InputError when it cannot
// listen on host:port.
std::unique_ptr<io::LiveSink> start_live_view(const scene::WorldConfig &config,
                                                  const std::string &host, int port);

}  // namespace hydrolink::app
