// `hydrolink run WORLD --view`: the viewer's page served while the run goes. /api/info says
// it is live and names the moving links; each binary message of the WebSocket /api/live is the
// newest frame (frame_message.hpp), sent at most kRate times per wall-clock second and only
// while someone watches. A client's text message "pause" holds the run between steps,
// "resume" lets it go on; the run also goes on when the last client leaves, so that a closed
// tab never holds it. Any other message closes that client's connection.
#pragma once

#include "hydrolink/io/live_sink.hpp"
#include "hydrolink/io/body_surfaces.hpp"
#include "hydrolink/scene/world_config.hpp"
#include "hydrolink/view/http_server.hpp"

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace hydrolink::view {

class LiveView final : public io::LiveSink {
 public:
  static constexpr double kRate = 30.0;

  // Serves on host:port (0: any free one) the page in web_dir; throws std::runtime_error when it
  // cannot listen or a page file is missing.
  LiveView(const scene::WorldConfig &config, const std::string &host, int port,
           const std::string &web_dir);
  // Sends what is waiting, closes the connections.
  ~LiveView() override;

  int port() const { return server_->port(); }
  int clients() const { return server_->broadcast()->clients(); }

  double rate() const override { return kRate; }
  bool watched() const override { return clients() > 0; }
  void offer(std::shared_ptr<const io::Snapshot> snapshot, double real_time_factor) override;
  bool paused() const override;
  void wait_while_paused(const std::atomic<bool> *interrupt) override;

 private:
  bool command(const std::string &text);
  void encode_loop();

  io::BodySurfaces surfaces_;
  double particle_radius_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::shared_ptr<const io::Snapshot> snapshot_;  // the newest offered
  double real_time_factor_ = 0.0;
  bool paused_ = false, dirty_ = false, stopping_ = false;
  bool snapshot_paused_ = false;  // the status snapshot_ is shown with
  std::optional<HttpServer> server_;  // after what its callbacks use, before the encoder
  std::thread encoder_;
};

}  // namespace hydrolink::view
