#include "hydrolink/view/live_view.hpp"

#include "hydrolink/view/frame_message.hpp"

#include <nlohmann/json.hpp>

#include <chrono>

namespace hydrolink::view {

LiveView::LiveView(const scene::WorldConfig &config, const std::string &host, int port,
                   const std::string &web_dir)
    : surfaces_(config), particle_radius_(config.particle_radius()) {
  std::map<std::string, Handler> routes = page_routes(web_dir);
  nlohmann::json links = nlohmann::json::array();
  for (const scene::Link &l : config.links) links.push_back(l.model + "::" + l.name);
  nlohmann::json solids = nlohmann::json::array();
  for (const scene::SolidConfig &s : config.solids) solids.push_back(s.name);
  const Response info{
      200, "application/json",
      nlohmann::json{{"live", true}, {"world", config.name}, {"links", links}, {"solids", solids}}
          .dump()};
  routes["/api/info"] = [info](const std::string &) { return info; };
  WebSocketRoute live{"/api/live", [this](const std::string &text) { return command(text); },
                      [this](int clients) {
                        if (clients > 0) return;
                        const std::lock_guard lock(mutex_);
                        paused_ = false;
                        changed_.notify_all();
                      }};
  server_.emplace(host, port, std::move(routes), std::move(live));
  encoder_ = std::thread([this] { encode_loop(); });
}

LiveView::~LiveView() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    changed_.notify_all();
  }
  encoder_.join();
  server_.reset();
}

void LiveView::offer(std::shared_ptr<const io::Snapshot> snapshot, double real_time_factor) {
  const std::lock_guard lock(mutex_);
  snapshot_ = std::move(snapshot);
  // Paused as offered: a pause asked for during the step that made it holds the run at it.
  snapshot_paused_ = paused_;
  real_time_factor_ = real_time_factor;
  dirty_ = true;
  changed_.notify_all();
}

bool LiveView::command(const std::string &text) {
  if (text != "pause" && text != "resume") return false;
  const std::lock_guard lock(mutex_);
  paused_ = text == "pause";
  // The page learns of a pause from the frame the run offers once it has stopped (the newest
  // offer may be older than that), and of a resume at once.
  if (!paused_) {
    snapshot_paused_ = false;
    dirty_ = snapshot_ != nullptr;
  }
  changed_.notify_all();
  return true;
}

bool LiveView::paused() const {
  const std::lock_guard lock(mutex_);
  return paused_;
}

void LiveView::wait_while_paused(const std::atomic<bool> *interrupt) {
  std::unique_lock lock(mutex_);
  // Woken by "resume" or the last client leaving; the interrupt flag is set by a signal
  // handler, which cannot notify, so it is looked at every 50 ms.
  while (paused_ && !(interrupt && interrupt->load()))
    changed_.wait_for(lock, std::chrono::milliseconds(50));
}

// Builds the messages off the simulation's thread, the newest snapshot only.
void LiveView::encode_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || dirty_; });
    if (!dirty_) return;
    dirty_ = false;
    const std::shared_ptr<const io::Snapshot> snapshot = snapshot_;
    const RunStatus status{true, snapshot_paused_, real_time_factor_};
    lock.unlock();
    const auto message = std::make_shared<const std::string>(
        encode_frame(snapshot->time, particle_radius_,
                     io::fluid_frame(snapshot->particles, snapshot->time, particle_radius_),
                     surfaces_.place(snapshot->links, snapshot->time), snapshot->solids, status));
    server_->broadcast()->send(message);
    lock.lock();
  }
}

}  // namespace hydrolink::view
