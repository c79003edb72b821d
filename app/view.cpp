#include "view.hpp"

#include "hydrolink/input_error.hpp"
#include "hydrolink/view/http_server.hpp"
#include "hydrolink/view/live_view.hpp"
#include "hydrolink/view/replay.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

namespace hydrolink::app {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_view_signal(int) { g_stop.store(true); }

// A port in use or a page file missing is the user's to fix (exit code 2, naming the option).
template <class Make>
auto or_input_error(const std::string &option, Make make) {
  try {
    return make();
  } catch (const std::runtime_error &e) {
    throw InputError(fmt::format("{}: {}", option, e.what()));
  }
}

}  // namespace

CLI::App *add_view_command(CLI::App &app, ViewArgs &a) {
  CLI::App *cmd = app.add_subcommand(
      "view", "Play a run's output in the browser: serves a viewer page until Ctrl-C");
  cmd->add_option("dir", a.dir, "Output directory of `hydrolink run`")->required();
  cmd->add_option("--port", a.port, "TCP port (0: any free one)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--host", a.host,
                  "Address to listen on; anything but 127.0.0.1 lets other machines watch")
      ->capture_default_str();
  return cmd;
}

int view_command(const ViewArgs &a) {
  std::map<std::string, view::Handler> routes = view::replay_routes(a.dir);
  routes.merge(view::page_routes(HYDROLINK_WEB_DIR));
  const auto server = or_input_error(fmt::format("--port {}", a.port), [&] {
    return view::HttpServer(a.host, a.port, std::move(routes));
  });
  std::signal(SIGINT, on_view_signal);
  std::signal(SIGTERM, on_view_signal);
  fmt::print("hydrolink view: playing {} at http://{}:{}/ (Ctrl-C to stop)\n", a.dir, a.host,
             server.port());
  std::fflush(stdout);
  while (!g_stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return 0;
}

std::unique_ptr<io::LiveSink> start_live_view(const scene::WorldConfig &config,
                                                  const std::string &host, int port) {
  auto live = or_input_error(fmt::format("--view {}", port), [&] {
    return std::make_unique<view::LiveView>(config, host, port, HYDROLINK_WEB_DIR);
  });
  // Printed even under --quiet: it is how the user finds the page.
  fmt::print("hydrolink run: watch at http://{}:{}/\n", host, live->port());
  std::fflush(stdout);
  return live;
}

}  // namespace hydrolink::app
