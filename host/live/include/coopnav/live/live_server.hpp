// coopnav/live/live_server.hpp — the live view: a WebSocket server speaking
// the Foxglove WebSocket protocol (subprotocol `foxglove.websocket.v1`) and,
// on the same port, plain HTTP for the operator page (`GET /`).
//
// Built on Boost.Beast/Asio (Debian's libboost-dev, header-only): one port
// for HTTP and WebSocket, no library to link, the asio io_context on one
// thread of its own (docs/live.md).
//
// Protocol (server side of foxglove.websocket.v1): on connect `serverInfo`
// (capabilities: clientPublish) and `advertise` (every channel, JSON encoding,
// `jsonschema` schemas); the client's `subscribe` / `unsubscribe`; message
// data as binary frames (opcode 0x01, uint32 subscription id, uint64
// timestamp in ns, little-endian, then the JSON payload); `status` messages.
// A client may advertise and publish on exactly one topic, `/operator/stop`
// (Options::on_operator_stop is called); any other client advertisement is
// refused with a status. Nothing else can be commanded.
//
// Threads. publish() and status() may be called from any thread: they copy
// the payload once into a shared buffer and post it to the server thread,
// never waiting. The server thread keeps, per client, a bounded send queue
// (Options::client_queue_bytes); a message that does not fit is dropped and
// counted for that client. A client whose write has not progressed for
// Options::stall_timeout_ms, that sends what the protocol does not allow
// (no JSON object, an unknown op, a binary frame on an unadvertised channel),
// or a message larger than Options::max_client_message_bytes is sent a status
// (error) and dropped. Everything posted and not yet taken by the server
// thread is bounded too (kMaxPendingBytes): beyond it publish() drops.
//
// Memory: per client the send queue's bytes, one read buffer of at most
// max_client_message_bytes, and the socket's kernel buffers (SO_SNDBUF set to
// 256 KiB). Not real-time code: never call it from the loop thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace coopnav::live {

// `[ADDR:]PORT` of --foxglove; ADDR defaults to 127.0.0.1. Throws
// std::invalid_argument naming the text when it is not one.
struct ListenAddress {
  std::string address = "127.0.0.1";
  std::uint16_t port = 0;
};
ListenAddress parse_listen_address(std::string_view text);

struct ServerChannel {
  std::string topic;
  std::string schema_name;
  std::string schema;  // JSON Schema text (schemaEncoding "jsonschema")
};

enum class StatusLevel : std::uint8_t { kInfo = 0, kWarning = 1, kError = 2 };

struct LiveServerOptions {
  ListenAddress listen;
  std::string name = "coopnav";
  std::string page_html;  // served at GET / (and /index.html); empty: 404
  std::size_t client_queue_bytes = 4u << 20;
  std::size_t max_client_message_bytes = 64u << 10;
  int stall_timeout_ms = 3000;
  // Called on the server thread when a client publishes on /operator/stop.
  std::function<void()> on_operator_stop;
  // Called on the server thread for each client dropped and why (for /log).
  std::function<void(const std::string&)> on_client_dropped;
};

struct LiveServerStats {
  std::uint64_t clients_connected = 0;  // now
  std::uint64_t clients_total = 0;      // WebSocket sessions accepted
  std::uint64_t clients_dropped = 0;    // closed by the server (stalled, garbage, too large)
  std::uint64_t http_requests = 0;
  std::uint64_t messages_sent = 0;     // message data frames queued to a subscriber
  std::uint64_t messages_dropped = 0;  // not queued: a client's queue full, or publish() beyond the pending bound
  std::uint64_t operator_stops = 0;
};

class LiveServer {
 public:
  static constexpr std::size_t kMaxPendingBytes = 16u << 20;

  // Binds and listens (a port in use is a std::runtime_error saying so), then
  // starts the server thread. The channel ids are their indexes + 1.
  LiveServer(const LiveServerOptions& options, std::vector<ServerChannel> channels);
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;
  ~LiveServer();  // stop()

  std::uint16_t port() const noexcept { return port_; }  // the bound port (0 asked: the one chosen)

  // Any thread. `channel`: an index into the channels given.
  void publish(std::size_t channel, std::uint64_t t_ns, std::string_view payload);
  // Any thread: a status message to every client.
  void status(StatusLevel level, const std::string& message);
  // True when some client subscribes to the channel (relaxed; any thread):
  // lets the caller skip encoding what nobody watches.
  bool subscribed(std::size_t channel) const noexcept;

  LiveServerStats stats() const;

  // Closes every client and the listener, joins the thread. Idempotent.
  void stop();

  struct Impl;  // the server thread's state (live_server.cpp)

 private:
  std::unique_ptr<Impl> impl_;
  std::uint16_t port_ = 0;
};

}  // namespace coopnav::live
