// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/api/http_api.h"

#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "daemon/api/access.h"
#include "daemon/api/routes.h"
#include "daemon/api/staff_page.h"

namespace ae::daemon {
namespace {

/// httplib's server with the listen backlog widened: the library's compiled-in backlog is 5, so
/// a burst of connections (200 clients at once) would see SYNs dropped and retried a second later.
class Server : public httplib::Server {
 public:
  void widen_backlog(int backlog) { ::listen(svr_sock_, backlog); }
};

void fill(httplib::Response& res, const ApiResponse& answer) {
  res.status = answer.status;
  res.set_content(answer.body, answer.content_type.c_str());
  res.set_header("Cache-Control", "no-store");
  res.set_header("X-Content-Type-Options", "nosniff");
  if (!answer.allow.empty()) res.set_header("Allow", answer.allow);
  if (answer.want_credentials) res.set_header("WWW-Authenticate", "Bearer");
}

std::string reason_for(int status) {
  switch (status) {
    case 400: return "bad request";
    case 404: return "no such route";
    case 413: return "request body over " + std::to_string(kMaxBodyBytes / 1024) + " kB";
    case 414: return "request URI too long";
    case 415: return "unsupported content encoding";
    default: return "HTTP error " + std::to_string(status);
  }
}

/// The Content-Length a request announces (0 when none; past any limit when unreadable).
std::uint64_t declared_length(const httplib::Request& req) {
  if (!req.has_header("Content-Length")) return 0;
  const std::string v = req.get_header_value("Content-Length");
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec != std::errc{} || end != v.data() + v.size()) return std::numeric_limits<std::uint64_t>::max();
  return n;
}

/// SO_REUSEADDR (a restarted daemon binds at once) but not httplib's default SO_REUSEPORT, with
/// which a second edutainerd would share the port silently instead of failing to start.
void reuse_address_only(socket_t sock) {
  int yes = 1;
  ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
}

}  // namespace

struct HttpApi::Impl {
  Control& control;
  show::ApiConfig config;
  HttpLimits limits;
  mutable std::mutex router_mutex;       // guards router: a reload may change the token
  std::shared_ptr<const Router> router;  // what the requests are handed to
  Server server;
  std::thread thread;
  std::atomic<bool> finished{false};
  std::string address;

  Impl(Control& c, show::ApiConfig cfg, HttpLimits l) : control{c}, config{std::move(cfg)}, limits{l} {}
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() { stop(); }

  /// Read the token (if required), bind and serve on a thread of its own.
  [[nodiscard]] Status start();
  /// Stop serving and join (waits for requests in flight).
  void stop();

  void handle(const httplib::Request& req, httplib::Response& res) const {
    ApiRequest request;
    request.method = req.method == "HEAD" ? "GET" : req.method;  // httplib drops the body for HEAD
    request.path = req.target.substr(0, req.target.find('?'));   // undecoded: routes.h
    request.authorization = req.get_header_value("Authorization");
    request.origin = req.get_header_value("Origin");
    request.host = req.get_header_value("Host");
    request.body = req.body;
    std::shared_ptr<const Router> r;
    {
      std::lock_guard lock(router_mutex);
      r = router;
    }
    fill(res, r->handle(request));
  }

  void install_handlers() {
    const size_t workers = limits.workers;
    server.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
    server.set_payload_max_length(kMaxBodyBytes);
    server.set_read_timeout(limits.read_timeout_s, 0);
    server.set_write_timeout(limits.write_timeout_s, 0);
    server.set_keep_alive_timeout(limits.keep_alive_timeout_s);
    server.set_keep_alive_max_count(limits.keep_alive_max);
    server.set_socket_options(reuse_address_only);
    server.set_tcp_nodelay(true);  // answers are one small write: no Nagle delay on a command
    const auto h = [this](const httplib::Request& req, httplib::Response& res) { handle(req, res); };
    for (auto add : {&httplib::Server::Get, &httplib::Server::Put, &httplib::Server::Delete, &httplib::Server::Patch})
      (server.*add)(".*", h);
    server.Post(".*", httplib::Server::Handler{h});
    server.Options(".*", h);
    // Refused from the headers, before any of the body is read: httplib 0.11 would read (and drop)
    // a whole oversized body before its own 413, and reads chunked bodies without its payload
    // limit. Every client of this API sends a Content-Length. The answer asks the client to close
    // (the unread body would otherwise be taken for the next request, and answered with a 400).
    server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
      std::optional<ApiResponse> refusal;
      if (req.has_header("Transfer-Encoding"))
        refusal = error_response(411, "send the body with a Content-Length (no Transfer-Encoding)");
      else if (declared_length(req) > kMaxBodyBytes)
        refusal = error_response(413, reason_for(413));
      if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
      fill(res, *refusal);
      res.set_header("Connection", "close");
      return httplib::Server::HandlerResponse::Handled;
    });
    // httplib's own refusals (413 over the payload limit, 400 unparsable, 414) get a JSON body too.
    server.set_error_handler(httplib::Server::HandlerWithResponse{[](const httplib::Request&, httplib::Response& res) {
      if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
      fill(res, error_response(res.status, reason_for(res.status)));
      return httplib::Server::HandlerResponse::Handled;
    }});
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
      fill(res, error_response(500, "internal error"));
    });
  }
};

Status HttpApi::Impl::start() {
  if (thread.joinable()) return fail("the API is already serving on " + address);
  const std::string listen_at = config.listen_at.empty() ? "[api] listen" : config.listen_at;
  auto listen = parse_listen(config.listen);
  if (!listen) return listen.error().context(listen_at);
  auto token = required_token(*listen, config.token_file);
  if (!token) return token.error().context(config.token_at.empty() ? "[api]" : config.token_at);
  router = std::make_shared<const Router>(control, *token, staff_page());
  install_handlers();

  errno = 0;
  int port = listen->port;
  if (port == 0) {
    port = server.bind_to_any_port(listen->host);
  } else if (!server.bind_to_port(listen->host, port)) {
    port = -1;
  }
  const std::string shown = listen->host.find(':') != std::string::npos ? "[" + listen->host + "]" : listen->host;
  if (port < 0)
    return fail(ErrorKind::io, "the API cannot listen on " + shown + ":" + std::to_string(listen->port) +
                                   (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()) +
                                   " (another edutainerd running? a wrong address?)")
        .context(listen_at);
  server.widen_backlog(limits.backlog);
  address = shown + ":" + std::to_string(port);
  finished = false;
  thread = std::thread([this] {
    server.listen_after_bind();
    finished = true;
  });
  // The socket already queues connections; wait for the accept loop so stop() can always end it.
  for (int i = 0; i < 2000 && !server.is_running() && !finished; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds{1});
  return ok();
}

void HttpApi::Impl::stop() {
  if (!thread.joinable()) return;
  // httplib's stop() only acts once its accept loop runs: repeat until the thread has ended.
  while (!finished) {
    if (server.is_running()) server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds{1});
  }
  thread.join();
}

HttpApi::HttpApi(Control& control, show::ApiConfig config, HttpLimits limits)
    : impl_{std::make_unique<Impl>(control, std::move(config), limits)} {}

HttpApi::~HttpApi() { stop(); }

Status HttpApi::start() {
  std::lock_guard lock(mutex_);
  return impl_->start();
}

Result<std::string> HttpApi::rebind(show::ApiConfig config) {
  std::lock_guard lock(mutex_);
  const bool same_address = config.listen == impl_->config.listen || config.listen == impl_->address;
  if (impl_->thread.joinable() && same_address) {
    // Only the token file changed: the address stays bound (binding it again would collide), the
    // requests from now on are checked against the new token.
    auto listen = parse_listen(config.listen);
    if (!listen) return listen.error().context(config.listen_at.empty() ? "[api] listen" : config.listen_at);
    auto token = required_token(*listen, config.token_file);
    if (!token) return token.error().context(config.token_at.empty() ? "[api]" : config.token_at);
    auto next = std::make_shared<const Router>(impl_->control, *token, staff_page());
    {
      std::lock_guard router(impl_->router_mutex);
      impl_->router = std::move(next);
    }
    impl_->config = std::move(config);
    return impl_->address;
  }
  auto next = std::make_unique<Impl>(impl_->control, std::move(config), impl_->limits);
  if (auto started = next->start(); !started) return started.error();
  // The old server may be answering the very request that asked for this (POST /api/v1/reload):
  // it is stopped on a thread of its own, which waits for its requests in flight.
  // Those retired earlier and done are joined now, so months of reloads leave no threads behind.
  std::erase_if(retiring_, [](Retiring& r) {
    if (!*r.done) return false;
    r.thread.join();
    return true;
  });
  auto done = std::make_shared<std::atomic<bool>>(false);
  retiring_.push_back({std::thread([old = std::move(impl_), done] {
                         old->stop();
                         *done = true;
                       }),
                       done});
  impl_ = std::move(next);
  return impl_->address;
}

std::string HttpApi::address() const {
  std::lock_guard lock(mutex_);
  return impl_->address;
}

void HttpApi::stop() {
  std::vector<Retiring> retiring;
  {
    std::lock_guard lock(mutex_);
    impl_->stop();
    retiring.swap(retiring_);
  }
  for (auto& r : retiring) r.thread.join();
}

}  // namespace ae::daemon
