// The WebSocket side of HttpServer: each client gets the newest message, never a queue. Every
// client has its own sender thread holding at most one message; a client that reads slowly or
// not at all blocks only that thread and skips the messages that came meanwhile, so it neither
// slows the sender of the messages nor grows memory.
#pragma once

#include <condition_variable>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

struct mg_connection;

namespace hydrolink::view {

struct WebSocketRoute {
  std::string path;  // e.g. "/api/live"
  // Each text message a client sends, on civetweb's thread of that client; false (or a binary
  // or malformed message) closes that client's connection only.
  std::function<bool(const std::string &text)> on_text;
  // The number of connected clients, whenever it changes.
  std::function<void(int clients)> on_clients;
};

class Broadcast {
 public:
  explicit Broadcast(WebSocketRoute route) : route_(std::move(route)) {}
  const std::string &path() const { return route_.path; }

  // Hands `message` (binary) to every client, replacing one a client has not started sending;
  // new clients get the newest one first. Never waits for a client.
  void send(std::shared_ptr<const std::string> message);
  int clients() const;

  // civetweb's callbacks (broadcast.cpp registers them through HttpServer).
  void open(mg_connection *connection);
  bool receive(mg_connection *connection, int bits, const char *data, std::size_t size);
  void close(mg_connection *connection);

 private:
  struct Client {
    mg_connection *connection;
    std::shared_ptr<const std::string> pending;
    bool closing = false;
    std::condition_variable wake;
    std::thread sender;
  };
  void run_sender(Client &client);

  WebSocketRoute route_;
  mutable std::mutex mutex_;
  std::list<Client> clients_;  // a list: a Client stays put while its thread runs
  std::shared_ptr<const std::string> newest_;
};

}  // namespace hydrolink::view
