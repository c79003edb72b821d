#include "hydrolink/view/http_server.hpp"

#include <civetweb.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace hydrolink::view {
namespace {

int on_request(mg_connection *connection, void *data) {
  const auto *server = static_cast<const HttpServer *>(data);
  const mg_request_info *request = mg_get_request_info(connection);
  const std::string path = request->local_uri_raw ? request->local_uri_raw : "";
  Response r;
  try {
    r = server->answer(path);
  } catch (const std::exception &e) {
    r = {500, "text/plain", e.what()};
  }
  mg_printf(connection,
            "HTTP/1.1 %d %s\r\nContent-Type: %s\r\nContent-Length: %zu\r\n"
            "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
            r.status, mg_get_response_code_text(connection, r.status), r.mime.c_str(),
            r.body.size());
  mg_write(connection, r.body.data(), r.body.size());
  return r.status;
}

std::string read_file(const std::filesystem::path &file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error(fmt::format(
        "{}: missing; the viewer's page needs it (scripts/setup.sh runs npm ci in web/)",
        file.string()));
  return {std::istreambuf_iterator<char>(in), {}};
}

int on_websocket_connect(const mg_connection *, void *) { return 0; }  // 0: accept

void on_websocket_ready(mg_connection *connection, void *data) {
  static_cast<Broadcast *>(data)->open(connection);
}

int on_websocket_data(mg_connection *connection, int bits, char *text, size_t size, void *data) {
  return static_cast<Broadcast *>(data)->receive(connection, bits, text, size) ? 1 : 0;
}

void on_websocket_close(const mg_connection *connection, void *data) {
  static_cast<Broadcast *>(data)->close(const_cast<mg_connection *>(connection));
}

}  // namespace

HttpServer::HttpServer(const std::string &host, int port, std::map<std::string, Handler> routes,
                       std::optional<WebSocketRoute> websocket)
    : routes_(std::move(routes)) {
  if (websocket) broadcast_ = std::make_unique<Broadcast>(std::move(*websocket));
  mg_init_library(0);
  const std::string listen = fmt::format("{}:{}", host, port);
  const std::string threads = std::to_string(kMaxWebSocketClients + 4);
  // civetweb pings a client every 5 s and closes one that has answered none for 30 s.
  const char *options[] = {"listening_ports",
                           listen.c_str(),
                           "num_threads",
                           threads.c_str(),
                           "enable_websocket_ping_pong",
                           "yes",
                           "websocket_timeout_ms",
                           "5000",
                           nullptr};
  mg_callbacks callbacks{};
  context_ = mg_start(&callbacks, nullptr, options);
  if (!context_) {
    mg_exit_library();
    throw std::runtime_error(fmt::format("cannot listen on {} (in use?)", listen));
  }
  mg_set_request_handler(context_, "/", on_request, this);
  if (broadcast_)
    mg_set_websocket_handler(context_, broadcast_->path().c_str(), on_websocket_connect,
                             on_websocket_ready, on_websocket_data, on_websocket_close,
                             broadcast_.get());
  mg_server_port ports[1];
  if (mg_get_server_ports(context_, 1, ports) > 0) port_ = ports[0].port;
}

HttpServer::~HttpServer() {
  mg_stop(context_);
  mg_exit_library();
}

Response HttpServer::answer(const std::string &path) const {
  if (const auto exact = routes_.find(path); exact != routes_.end()) return exact->second("");
  // The longest prefix route ("/api/frame/") below the path.
  for (auto it = routes_.upper_bound(path); it != routes_.begin();) {
    --it;
    const std::string &prefix = it->first;
    if (prefix.back() == '/' && prefix.size() > 1 && path.starts_with(prefix))
      return it->second(path.substr(prefix.size()));
  }
  return {404, "text/plain", "not found\n"};
}

std::map<std::string, Handler> page_routes(const std::string &web_dir) {
  const std::filesystem::path web(web_dir), three = web / "node_modules" / "three";
  const std::pair<const char *, std::pair<std::filesystem::path, const char *>> files[] = {
      {"/", {web / "index.html", "text/html; charset=utf-8"}},
      {"/viewer.js", {web / "viewer.js", "text/javascript"}},
      {"/three.module.js", {three / "build" / "three.module.js", "text/javascript"}},
      {"/three.core.js", {three / "build" / "three.core.js", "text/javascript"}},
      {"/OrbitControls.js",
       {three / "examples" / "jsm" / "controls" / "OrbitControls.js", "text/javascript"}}};
  std::map<std::string, Handler> routes;
  for (const auto &[url, file] : files) {
    const Response page{200, file.second, read_file(file.first)};  // read once, at start
    routes[url] = [page](const std::string &) { return page; };
  }
  return routes;
}

}  // namespace hydrolink::view
