#include "hydrolink/view/broadcast.hpp"

#include <civetweb.h>

#include <algorithm>

namespace hydrolink::view {

void Broadcast::send(std::shared_ptr<const std::string> message) {
  const std::lock_guard lock(mutex_);
  newest_ = message;
  for (Client &c : clients_) {
    c.pending = message;
    c.wake.notify_one();
  }
}

int Broadcast::clients() const {
  const std::lock_guard lock(mutex_);
  return int(clients_.size());
}

void Broadcast::run_sender(Client &client) {
  std::unique_lock lock(mutex_);
  for (;;) {
    client.wake.wait(lock, [&] { return client.closing || client.pending; });
    if (client.closing) return;
    const std::shared_ptr<const std::string> message = std::move(client.pending);
    client.pending = nullptr;
    lock.unlock();
    // Blocks while the client's socket is full; civetweb gives up at its request timeout or
    // when the server stops. A failed write leaves the connection to its reading thread.
    const int written = mg_websocket_write(client.connection, MG_WEBSOCKET_OPCODE_BINARY,
                                           message->data(), message->size());
    lock.lock();
    if (written <= 0) return;
  }
}

void Broadcast::open(mg_connection *connection) {
  int count = 0;
  {
    const std::lock_guard lock(mutex_);
    Client &c = clients_.emplace_back();
    c.connection = connection;
    c.pending = newest_;
    c.sender = std::thread([this, &c] { run_sender(c); });
    count = int(clients_.size());
  }
  if (route_.on_clients) route_.on_clients(count);
}

bool Broadcast::receive(mg_connection *connection, int bits, const char *data, std::size_t size) {
  switch (bits & 0x0f) {
    case MG_WEBSOCKET_OPCODE_TEXT:
      return route_.on_text && route_.on_text(std::string(data, size));
    case MG_WEBSOCKET_OPCODE_PING:
      mg_websocket_write(connection, MG_WEBSOCKET_OPCODE_PONG, data, size);
      return true;
    case MG_WEBSOCKET_OPCODE_PONG:
      return true;
    default:  // binary, continuation (the page never fragments), close
      return false;
  }
}

void Broadcast::close(mg_connection *connection) {
  std::thread sender;
  int count = 0;
  {
    const std::lock_guard lock(mutex_);
    const auto c = std::find_if(clients_.begin(), clients_.end(),
                                [&](const Client &x) { return x.connection == connection; });
    if (c == clients_.end()) return;
    c->closing = true;
    c->wake.notify_one();
    sender = std::move(c->sender);
  }
  sender.join();  // outside the lock: the sender takes it to finish
  {
    const std::lock_guard lock(mutex_);
    clients_.remove_if([&](const Client &x) { return x.connection == connection; });
    count = int(clients_.size());
  }
  if (route_.on_clients) route_.on_clients(count);
}

}  // namespace hydrolink::view
