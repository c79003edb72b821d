// A small HTTP server (civetweb) for the viewer: it answers only the exact paths it was given, so
// no URL reaches a file outside them ("../", encoded or not, is a 404 like any other unknown
// path), and at most one WebSocket path (view/broadcast.hpp). Requests are answered on
// civetweb's own threads; a handler must be safe to call from several at once.
#pragma once

#include "hydrolink/view/broadcast.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

struct mg_context;

namespace hydrolink::view {

struct Response {
  int status = 200;
  std::string mime = "text/plain";
  std::string body;
};

// Called with the part of the path after its route's prefix.
using Handler = std::function<Response(const std::string &rest)>;

class HttpServer {
 public:
  // `routes`: exact paths ("/", "/viewer.js") and prefixes ending in '/' ("/api/frame/"), each
  // with its handler. Binds host:port (port 0: any free one); throws std::runtime_error when it
  // cannot. Each WebSocket client holds one of civetweb's threads: kMaxWebSocketClients watch at
  // once, and a few more threads answer plain requests.
  HttpServer(const std::string &host, int port, std::map<std::string, Handler> routes,
             std::optional<WebSocketRoute> websocket = {});
  static constexpr int kMaxWebSocketClients = 12;
  ~HttpServer();
  HttpServer(const HttpServer &) = delete;
  HttpServer &operator=(const HttpServer &) = delete;

  int port() const { return port_; }
  // Answers one request path (used by civetweb's threads, and by tests without a socket).
  Response answer(const std::string &path) const;
  // The WebSocket path's clients; null without one.
  Broadcast *broadcast() const { return broadcast_.get(); }

 private:
  std::map<std::string, Handler> routes_;
  std::unique_ptr<Broadcast> broadcast_;
  mg_context *context_ = nullptr;
  int port_ = 0;
};

// The page's files in `web_dir`: index.html, viewer.js, and three.js from web_dir/node_modules
// (installed by `npm ci` in web/). Throws std::runtime_error naming a missing file.
std::map<std::string, Handler> page_routes(const std::string &web_dir);

}  // namespace hydrolink::view
