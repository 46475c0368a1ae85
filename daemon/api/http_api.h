// SPDX-License-Identifier: GPL-2.0-or-later
// The HTTP server of the API and staff page (cpp-httplib): carries requests to Router (routes.h)
// and its answers back. A bounded pool of worker threads, keep-alive limits, read and write
// timeouts and a 64 kB body limit (413 from the Content-Length, before the body is read), so a
// flood or a slow client costs the show nothing: the workers call Control, never the lights.
// Built without AE_WITH_HTTP, start() fails saying so and the daemon runs without its API.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "daemon/api/control.h"
#include "daemon/show/show_file.h"
#include "firmware_iface/core/result.h"

namespace ae::daemon {

/// The largest request body taken (413 above it).
inline constexpr std::size_t kMaxBodyBytes = 64 * 1024;

struct HttpLimits {
  std::size_t workers = 16;          // threads serving connections; more connections queue
  int backlog = 512;                 // pending connections the kernel holds before accept
  int read_timeout_s = 5;            // a client silent this long mid-request is dropped
  int write_timeout_s = 5;           // ... or not reading its answer
  int keep_alive_timeout_s = 2;      // an idle kept-alive connection holds a worker this long
  std::size_t keep_alive_max = 100;  // requests on one connection before it is closed
};

class HttpApi {
 public:
  HttpApi(Control& control, show::ApiConfig config, HttpLimits limits = {});
  ~HttpApi();  // stops
  HttpApi(const HttpApi&) = delete;
  HttpApi& operator=(const HttpApi&) = delete;

  /// Read the token (if required), bind and serve on a thread of its own.
  /// @return an error naming the address (bad listen, missing token file, port taken) and the
  ///         server is not running; once ok, address() is the bound address
  [[nodiscard]] Status start();
  /// Serve on `config` instead (a reload moved [api] listen or token_file). The new address is
  /// bound first: on any error (bad listen, token file, address taken or not on this machine)
  /// the running listener keeps serving and the error, naming the show file's key, is returned.
  /// Once bound, the old listener stops accepting and is stopped on a thread of its own, so this
  /// may be called from one of its own requests (POST /api/v1/reload). Thread-safe, but not
  /// while stop() runs (edutainerd detaches the reload from the API before it stops it).
  /// @return the new "HOST:PORT"
  [[nodiscard]] Result<std::string> rebind(show::ApiConfig config);
  /// "HOST:PORT" as bound (the real port when config.listen asked for port 0); "" before start.
  [[nodiscard]] std::string address() const;
  /// Stop serving and join the threads (idempotent; waits for requests in flight).
  void stop();

 private:
  struct Impl;
  mutable std::mutex mutex_;  // guards impl_ and retiring_
  std::unique_ptr<Impl> impl_;
  struct Retiring {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::vector<Retiring> retiring_;  // old listeners being stopped after a rebind
};

}  // namespace ae::daemon
