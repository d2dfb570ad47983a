// The Foxglove WebSocket server and the operator page's HTTP; see live_server.hpp.
#include "coopnav/live/live_server.hpp"

#include <array>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <charconv>
#include <chrono>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "coopnav/telemetry/json_reader.hpp"
#include "coopnav/telemetry/json_writer.hpp"

namespace coopnav::live {

namespace json_in = telemetry::json_in;

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::string_view kStopTopic = "/operator/stop";

ListenAddress parse_listen_address(std::string_view text) {
  ListenAddress a;
  std::string_view port = text;
  if (const std::size_t colon = text.rfind(':'); colon != std::string_view::npos) {
    a.address = std::string(text.substr(0, colon));
    port = text.substr(colon + 1);
    if (a.address.size() >= 2 && a.address.front() == '[' && a.address.back() == ']')
      a.address = a.address.substr(1, a.address.size() - 2);
    boost::system::error_code ec;
    net::ip::make_address(a.address, ec);
    if (ec || a.address.empty())
      throw std::invalid_argument("--foxglove '" + std::string(text) + "': '" + a.address + "' is not an IP address");
  }
  unsigned value = 0;
  const auto r = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || r.ec != std::errc() || r.ptr != port.data() + port.size() || value > 65535)
    throw std::invalid_argument("--foxglove '" + std::string(text) + "': expected [ADDR:]PORT, PORT 0..65535");
  a.port = static_cast<std::uint16_t>(value);
  return a;
}

namespace {

std::string status_json(StatusLevel level, std::string_view message) {
  telemetry::JsonWriter j;
  j.begin_object().key("op").value("status").key("level").value(static_cast<int>(level));
  j.key("message").value(message).end_object();
  return j.str();
}

bool as_u32(const json_in::Value* v, std::uint32_t& out) {
  if (v == nullptr || !v->is_number() || v->number < 0 || v->number > 4294967295.0 ||
      v->number != static_cast<double>(static_cast<std::uint32_t>(v->number)))
    return false;
  out = static_cast<std::uint32_t>(v->number);
  return true;
}

}  // namespace

class WsSession;

struct LiveServer::Impl {
  LiveServerOptions options;
  std::vector<ServerChannel> channels;
  std::string server_info, advertise;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::set<std::shared_ptr<WsSession>> sessions;    // server thread
  std::unique_ptr<std::atomic<int>[]> subscribers;  // per channel
  std::atomic<std::size_t> pending_bytes{0};
  std::thread thread;
  bool stopped = false;
  std::mutex stop_mutex;

  std::atomic<std::uint64_t> clients_connected{0}, clients_total{0}, clients_dropped{0}, http_requests{0},
      messages_sent{0}, messages_dropped{0}, operator_stops{0};

  void accept();
};

// One WebSocket client. Every member function runs on the server thread.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(LiveServer::Impl& server, tcp::socket socket)
      : server_(server), ws_(std::move(socket)), timer_(server.ioc) {}

  void run(http::request<http::string_body> request) {
    ws_.set_option(websocket::stream_base::timeout{std::chrono::seconds(10), websocket::stream_base::none(), false});
    const bool wants = request[http::field::sec_websocket_protocol].find(kSubprotocol) != beast::string_view::npos;
    ws_.set_option(websocket::stream_base::decorator([wants](websocket::response_type& res) {
      if (wants) res.set(http::field::sec_websocket_protocol, kSubprotocol);
      res.set(http::field::server, "coopnav");
    }));
    // The limit is ours (on_read): Beast's own would close before the status is sent.
    ws_.read_message_max(std::uint64_t{1} << 40);
    ws_.auto_fragment(false);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  // A channel's message: one data frame per subscription of this client.
  void send_message(std::size_t channel, std::uint64_t t_ns, const std::shared_ptr<const std::string>& payload) {
    if (!open_ || dropping_) return;
    for (const auto& [sub, ch] : subscriptions_) {
      if (ch != channel) continue;
      Out o;
      o.binary = true;
      o.header[0] = 0x01;
      for (std::size_t k = 0; k < 4; ++k) o.header[1 + k] = static_cast<std::uint8_t>(sub >> (8 * k));
      for (std::size_t k = 0; k < 8; ++k) o.header[5 + k] = static_cast<std::uint8_t>(t_ns >> (8 * k));
      o.body = payload;
      if (enqueue(std::move(o))) {
        server_.messages_sent.fetch_add(1, std::memory_order_relaxed);
      } else {
        ++dropped_;
        server_.messages_dropped.fetch_add(1, std::memory_order_relaxed);
      }
    }
  }

  void send_text(std::string text, bool force = false) {
    if (!open_ || (dropping_ && !force)) return;
    Out o;
    o.body = std::make_shared<const std::string>(std::move(text));
    if (force) {
      queued_bytes_ += o.body->size();
      queue_.push_back(std::move(o));
      write_next();
      return;
    }
    if (!enqueue(std::move(o))) server_.messages_dropped.fetch_add(1, std::memory_order_relaxed);
  }

  void status(StatusLevel level, std::string_view message) { send_text(status_json(level, message)); }

  // Sends the reason as an error status, then closes (at once if the client does not read).
  void drop(const std::string& reason) {
    if (dropping_ || !open_) return;
    server_.clients_dropped.fetch_add(1, std::memory_order_relaxed);
    if (server_.options.on_client_dropped) server_.options.on_client_dropped(reason);
    send_text(status_json(StatusLevel::kError, reason + ": connection closed"), true);
    dropping_ = true;
    drop_started_ = Clock::now();
    if (!writing_) close();
  }

  void close() {
    if (!open_) return;
    open_ = false;
    for (const auto& [sub, ch] : subscriptions_) server_.subscribers[ch].fetch_sub(1, std::memory_order_relaxed);
    subscriptions_.clear();
    beast::error_code ec;
    timer_.cancel();
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).socket().close(ec);
    server_.clients_connected.fetch_sub(1, std::memory_order_relaxed);
    server_.sessions.erase(shared_from_this());
  }

 private:
  struct Out {
    bool binary = false;
    std::array<std::uint8_t, 13> header{};
    std::shared_ptr<const std::string> body;
    std::size_t size() const { return (binary ? header.size() : 0) + body->size(); }
  };

  bool enqueue(Out o) {
    const std::size_t n = o.size();
    if (queued_bytes_ + n > server_.options.client_queue_bytes) return false;
    queued_bytes_ += n;
    queue_.push_back(std::move(o));
    write_next();
    return true;
  }

  void write_next() {
    if (writing_ || queue_.empty() || !open_) return;
    writing_ = true;
    write_started_ = Clock::now();
    const Out& o = queue_.front();
    ws_.binary(o.binary);
    auto done = [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_write(ec); };
    if (o.binary) {
      const std::array<net::const_buffer, 2> buffers{net::buffer(o.header), net::buffer(*o.body)};
      ws_.async_write(buffers, std::move(done));
    } else {
      ws_.async_write(net::buffer(*o.body), std::move(done));
    }
  }

  void on_write(beast::error_code ec) {
    writing_ = false;
    if (!queue_.empty()) {
      queued_bytes_ -= queue_.front().size();
      queue_.pop_front();
    }
    if (ec) return close();
    if (dropping_) {
      // The status (the last thing queued) has gone out: no more sending;
      // the socket closes when the client closes or the drop's second is up.
      if (queue_.empty()) {
        beast::error_code ignored;
        beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      // Skip data queued before the status.
      while (queue_.size() > 1) {
        queued_bytes_ -= queue_.front().size();
        queue_.pop_front();
      }
    }
    write_next();
  }

  void on_accept(beast::error_code ec) {
    if (ec) {
      server_.sessions.erase(shared_from_this());
      return;
    }
    open_ = true;
    server_.clients_total.fetch_add(1, std::memory_order_relaxed);
    server_.clients_connected.fetch_add(1, std::memory_order_relaxed);
    boost::system::error_code ignored;
    beast::get_lowest_layer(ws_).socket().set_option(net::socket_base::send_buffer_size(256 * 1024), ignored);
    send_text(server_.server_info);
    send_text(server_.advertise);
    tick();
    read();
  }

  void tick() {
    timer_.expires_after(std::chrono::milliseconds(250));
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec || !self->open_) return;
      const auto now = Clock::now();
      const auto stall = std::chrono::milliseconds(self->server_.options.stall_timeout_ms);
      if (self->dropping_ && now - self->drop_started_ > std::chrono::seconds(1)) {
        // A client that does not read: reset the connection, so the kernel
        // drops what it still holds for it (SO_LINGER 0).
        if (self->writing_) {
          beast::error_code ignored;
          beast::get_lowest_layer(self->ws_).socket().set_option(net::socket_base::linger(true, 0), ignored);
        }
        return self->close();
      }
      if (!self->dropping_ && self->writing_ && now - self->write_started_ > stall) {
        self->drop("the client did not read for " + std::to_string(self->server_.options.stall_timeout_ms) + " ms (" +
                   std::to_string(self->dropped_) + " messages dropped)");
        if (!self->open_) return;
      }
      self->tick();
    });
  }

  void read() {
    ws_.async_read_some(buffer_, 16384,
                        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (!open_) return;
    if (dropping_) {
      // Being dropped: what the client still sends is read and discarded (a
      // close with unread data would reset the connection before the status
      // reaches it) until it closes or the drop's second is up.
      buffer_.consume(buffer_.size());
      if (ec) return close();
      return read();
    }
    if (ec == websocket::error::message_too_big || buffer_.size() > server_.options.max_client_message_bytes) {
      drop("a client message larger than " + std::to_string(server_.options.max_client_message_bytes) + " bytes");
      buffer_.consume(buffer_.size());
      if (open_) read();
      return;
    }
    if (ec) return close();
    if (!ws_.is_message_done()) return read();
    const std::string_view data(static_cast<const char*>(buffer_.data().data()), buffer_.size());
    if (ws_.got_text()) {
      on_text(data);
    } else {
      on_binary(data);
    }
    buffer_.consume(buffer_.size());
    if (open_) read();
  }

  void on_text(std::string_view text) {
    std::string error;
    const auto doc = json_in::parse(text, &error);
    if (!doc) return drop("not JSON (" + error + ")");
    const json_in::Value* op = doc->is_object() ? doc->find("op") : nullptr;
    if (op == nullptr || !op->is_string()) return drop("not a protocol message (a JSON object with an \"op\")");
    if (op->text == "subscribe") return subscribe(*doc);
    if (op->text == "unsubscribe") return unsubscribe(*doc);
    if (op->text == "advertise") return client_advertise(*doc);
    if (op->text == "unadvertise") return client_unadvertise(*doc);
    static constexpr std::array<std::string_view, 9> kKnown{"getParameters",
                                                            "setParameters",
                                                            "subscribeParameterUpdates",
                                                            "unsubscribeParameterUpdates",
                                                            "subscribeConnectionGraph",
                                                            "unsubscribeConnectionGraph",
                                                            "callService",
                                                            "fetchAsset",
                                                            "serviceCallRequest"};
    for (const std::string_view k : kKnown) {
      if (op->text == k) return status(StatusLevel::kError, "'" + op->text + "' is not supported by this server");
    }
    drop("unknown op '" + op->text.substr(0, 40) + "'");
  }

  void subscribe(const json_in::Value& doc) {
    const json_in::Value* subs = doc.find("subscriptions");
    if (subs == nullptr || !subs->is_array()) return drop("subscribe without a 'subscriptions' array");
    for (const json_in::Value& s : subs->items) {
      std::uint32_t id = 0, channel = 0;
      if (!s.is_object() || !as_u32(s.find("id"), id) || !as_u32(s.find("channelId"), channel))
        return drop("subscribe: each subscription needs integer 'id' and 'channelId'");
      if (channel == 0 || channel > server_.channels.size()) {
        status(StatusLevel::kWarning, "subscribe: no channel " + std::to_string(channel));
        continue;
      }
      if (subscriptions_.count(id) != 0) {
        status(StatusLevel::kWarning, "subscribe: subscription id " + std::to_string(id) + " is in use");
        continue;
      }
      subscriptions_[id] = channel - 1;
      server_.subscribers[channel - 1].fetch_add(1, std::memory_order_relaxed);
    }
  }

  void unsubscribe(const json_in::Value& doc) {
    const json_in::Value* ids = doc.find("subscriptionIds");
    if (ids == nullptr || !ids->is_array()) return drop("unsubscribe without a 'subscriptionIds' array");
    for (const json_in::Value& v : ids->items) {
      std::uint32_t id = 0;
      if (!as_u32(&v, id)) return drop("unsubscribe: subscription ids are integers");
      const auto it = subscriptions_.find(id);
      if (it == subscriptions_.end()) continue;
      server_.subscribers[it->second].fetch_sub(1, std::memory_order_relaxed);
      subscriptions_.erase(it);
    }
  }

  void client_advertise(const json_in::Value& doc) {
    const json_in::Value* chs = doc.find("channels");
    if (chs == nullptr || !chs->is_array()) return drop("advertise without a 'channels' array");
    for (const json_in::Value& c : chs->items) {
      std::uint32_t id = 0;
      const json_in::Value* topic = c.is_object() ? c.find("topic") : nullptr;
      if (!as_u32(c.is_object() ? c.find("id") : nullptr, id) || topic == nullptr || !topic->is_string())
        return drop("advertise: each channel needs an integer 'id' and a 'topic'");
      const json_in::Value* encoding = c.find("encoding");
      if (topic->text != kStopTopic) {
        status(StatusLevel::kError,
               "a client may publish on " + std::string(kStopTopic) + " only, not '" + topic->text.substr(0, 80) + "'");
        continue;
      }
      if (encoding == nullptr || !encoding->is_string() || encoding->text != "json") {
        status(StatusLevel::kError, std::string(kStopTopic) + ": encoding must be json");
        continue;
      }
      stop_channels_.insert(id);
    }
  }

  void client_unadvertise(const json_in::Value& doc) {
    const json_in::Value* ids = doc.find("channelIds");
    if (ids == nullptr || !ids->is_array()) return drop("unadvertise without a 'channelIds' array");
    for (const json_in::Value& v : ids->items) {
      std::uint32_t id = 0;
      if (as_u32(&v, id)) stop_channels_.erase(id);
    }
  }

  void on_binary(std::string_view data) {
    if (data.size() < 5 || static_cast<std::uint8_t>(data[0]) != 0x01)
      return drop("a binary message that is not client message data (opcode 0x01)");
    std::uint32_t id = 0;
    for (std::size_t k = 0; k < 4; ++k)
      id |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(data[1 + k])) << (8 * k);
    if (stop_channels_.count(id) == 0)
      return drop("message data on channel " + std::to_string(id) + ", not advertised");
    server_.operator_stops.fetch_add(1, std::memory_order_relaxed);
    if (server_.options.on_operator_stop) server_.options.on_operator_stop();
    status(StatusLevel::kInfo, "operator stop received: the mission stops");
  }

  LiveServer::Impl& server_;
  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer timer_;
  beast::flat_buffer buffer_;
  std::deque<Out> queue_;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false, open_ = false, dropping_ = false;
  Clock::time_point write_started_{}, drop_started_{};
  std::map<std::uint32_t, std::size_t> subscriptions_;  // subscription id -> channel index
  std::set<std::uint32_t> stop_channels_;               // the client's /operator/stop channel ids
  std::uint64_t dropped_ = 0;
};

// One HTTP connection: the operator page, or the upgrade to a WebSocket session.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(LiveServer::Impl& server, tcp::socket socket)
      : server_(server), stream_(std::move(socket)), buffer_(16384) {}

  void run() {
    parser_.emplace();
    parser_->header_limit(8192);
    parser_->body_limit(4096);
    stream_.expires_after(std::chrono::seconds(10));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted) {
      return shutdown();
    }
    server_.http_requests.fetch_add(1, std::memory_order_relaxed);
    if (ec) return respond(http::status::bad_request, "text/plain", "bad request: " + ec.message() + "\n", 11);
    http::request<http::string_body> req = parser_->release();
    if (websocket::is_upgrade(req)) {
      stream_.expires_never();
      auto ws = std::make_shared<WsSession>(server_, stream_.release_socket());
      server_.sessions.insert(ws);
      ws->run(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return respond(http::status::method_not_allowed, "text/plain", "only GET\n", req.version());
    const beast::string_view target = req.target();
    if ((target == "/" || target == "/index.html") && !server_.options.page_html.empty())
      return respond(http::status::ok, "text/html; charset=utf-8", server_.options.page_html, req.version());
    return respond(http::status::not_found, "text/plain", "not found\n", req.version());
  }

  void respond(http::status status, const char* type, std::string body, unsigned version) {
    auto res = std::make_shared<http::response<http::string_body>>(status, version);
    res->set(http::field::server, "coopnav");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(false);
    res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(stream_, *res,
                      [self = shared_from_this(), res](beast::error_code, std::size_t) { self->shutdown(); });
  }

  void shutdown() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.socket().close(ec);
  }

  LiveServer::Impl& server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

void LiveServer::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpSession>(*this, std::move(socket))->run();
    accept();
  });
}

LiveServer::LiveServer(const LiveServerOptions& options, std::vector<ServerChannel> channels)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->channels = std::move(channels);
  impl_->subscribers = std::make_unique<std::atomic<int>[]>(impl_->channels.size());
  for (std::size_t i = 0; i < impl_->channels.size(); ++i) impl_->subscribers[i].store(0);
  {
    telemetry::JsonWriter j;
    j.begin_object().key("op").value("serverInfo").key("name").value(options.name);
    j.key("capabilities").begin_array().value("clientPublish").end_array();
    j.key("supportedEncodings").begin_array().value("json").end_array();
    j.key("metadata").begin_object().key("stop_topic").value(kStopTopic).end_object();
    j.key("sessionId").value(std::to_string(Clock::now().time_since_epoch().count()));
    j.end_object();
    impl_->server_info = j.str();
  }
  {
    telemetry::JsonWriter j;
    j.begin_object().key("op").value("advertise").key("channels").begin_array();
    for (std::size_t i = 0; i < impl_->channels.size(); ++i) {
      const ServerChannel& c = impl_->channels[i];
      j.begin_object().key("id").value(static_cast<long long>(i + 1)).key("topic").value(c.topic);
      j.key("encoding").value("json").key("schemaName").value(c.schema_name).key("schema").value(c.schema);
      j.key("schemaEncoding").value("jsonschema").end_object();
    }
    j.end_array().end_object();
    impl_->advertise = j.str();
  }
  const ListenAddress& l = options.listen;
  boost::system::error_code ec;
  const net::ip::address address = net::ip::make_address(l.address, ec);
  if (ec) throw std::runtime_error("--foxglove: '" + l.address + "' is not an IP address");
  const tcp::endpoint endpoint(address, l.port);
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (ec == net::error::address_in_use) {
    throw std::runtime_error("--foxglove: port " + std::to_string(l.port) + " on " + l.address +
                             " is in use (another coopnav or viewer server?); choose another port");
  }
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("--foxglove: cannot listen on " + l.address + ":" + std::to_string(l.port) + ": " +
                             ec.message());
  }
  port_ = impl_->acceptor.local_endpoint().port();
  impl_->accept();
  impl_->thread = std::thread([impl = impl_.get()] { impl->ioc.run(); });
}

LiveServer::~LiveServer() { stop(); }

void LiveServer::publish(std::size_t channel, std::uint64_t t_ns, std::string_view payload) {
  if (channel >= impl_->channels.size()) return;
  if (impl_->subscribers[channel].load(std::memory_order_relaxed) <= 0) return;
  const std::size_t n = payload.size();
  if (impl_->pending_bytes.fetch_add(n, std::memory_order_relaxed) + n > kMaxPendingBytes) {
    impl_->pending_bytes.fetch_sub(n, std::memory_order_relaxed);
    impl_->messages_dropped.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  auto body = std::make_shared<const std::string>(payload);
  net::post(impl_->ioc, [impl = impl_.get(), channel, t_ns, body, n] {
    impl->pending_bytes.fetch_sub(n, std::memory_order_relaxed);
    // A copy: a session may close (and leave the set) while being sent to.
    const std::vector<std::shared_ptr<WsSession>> sessions(impl->sessions.begin(), impl->sessions.end());
    for (const auto& s : sessions) s->send_message(channel, t_ns, body);
  });
}

void LiveServer::status(StatusLevel level, const std::string& message) {
  net::post(impl_->ioc, [impl = impl_.get(), level, message] {
    const std::vector<std::shared_ptr<WsSession>> sessions(impl->sessions.begin(), impl->sessions.end());
    for (const auto& s : sessions) s->status(level, message);
  });
}

bool LiveServer::subscribed(std::size_t channel) const noexcept {
  return channel < impl_->channels.size() && impl_->subscribers[channel].load(std::memory_order_relaxed) > 0;
}

LiveServerStats LiveServer::stats() const {
  LiveServerStats s;
  const Impl& i = *impl_;
  s.clients_connected = i.clients_connected.load();
  s.clients_total = i.clients_total.load();
  s.clients_dropped = i.clients_dropped.load();
  s.http_requests = i.http_requests.load();
  s.messages_sent = i.messages_sent.load();
  s.messages_dropped = i.messages_dropped.load();
  s.operator_stops = i.operator_stops.load();
  return s;
}

void LiveServer::stop() {
  const std::lock_guard<std::mutex> lock(impl_->stop_mutex);
  if (impl_->stopped) return;
  impl_->stopped = true;
  net::post(impl_->ioc, [impl = impl_.get()] {
    beast::error_code ec;
    impl->acceptor.close(ec);
    const std::vector<std::shared_ptr<WsSession>> sessions(impl->sessions.begin(), impl->sessions.end());
    for (const auto& s : sessions) s->close();
    impl->sessions.clear();
  });
  // Let the closes run, then end the loop (pending HTTP reads end by their timeout otherwise).
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  impl_->ioc.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

}  // namespace coopnav::live
