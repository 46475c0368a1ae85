// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/server/modbus_slave.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <modbus.h>
#include <netdb.h>
#include <poll.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include "sim/server/modbus_pdu.h"

namespace ae::sim {

namespace {

using Steady = std::chrono::steady_clock;

std::string errno_text(int e) { return std::strerror(e); }

/// "127.0.0.1:1502" or "[::1]:1502" for a bound socket.
std::string bound_address(int fd, int& port) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  auto* sa = static_cast<sockaddr*>(static_cast<void*>(&addr));
  if (::getsockname(fd, sa, &len) != 0) return "?";
  char host[NI_MAXHOST] = {};
  char serv[NI_MAXSERV] = {};
  if (::getnameinfo(sa, len, host, sizeof host, serv, sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) != 0) return "?";
  port = std::atoi(serv);
  const std::string h = host;
  return (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" + serv;
}

}  // namespace

struct ModbusSlave::Tcp {
  struct Client {
    int fd = -1;
    Bytes in;
    Bytes out;
    std::optional<Steady::time_point> partial_since;  // first byte of an incomplete frame
  };
  TcpLimits limits;
  int listen_fd = -1;
  std::vector<Client> clients;
  ~Tcp() {
    for (Client& c : clients) ::close(c.fd);
    if (listen_fd >= 0) ::close(listen_fd);
  }
};

struct ModbusSlave::Rtu {
  modbus_t* ctx = nullptr;
  std::vector<std::uint8_t> query = std::vector<std::uint8_t>(MODBUS_MAX_ADU_LENGTH);
  ~Rtu() {
    if (ctx != nullptr) {
      modbus_close(ctx);
      modbus_free(ctx);
    }
  }
};

ModbusSlave::ModbusSlave(ModbusDevice& device, std::uint8_t unit) : device_{device}, unit_{unit} {}

ModbusSlave::~ModbusSlave() = default;

std::size_t ModbusSlave::clients() const { return tcp_ ? tcp_->clients.size() : 0; }

Result<std::unique_ptr<ModbusSlave>> ModbusSlave::tcp(const std::string& host, int port, ModbusDevice& device,
                                                      std::uint8_t unit, const TcpLimits& limits) {
  const std::string where = host + ":" + std::to_string(port);
  if (host.empty()) return fail(ErrorKind::invalid_input, "failed to listen on " + where + ": no host given");
  if (port < 0 || port > 65535)
    return fail(ErrorKind::invalid_input, "failed to listen on " + where + ": port outside 0..65535");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0)
    return fail(ErrorKind::invalid_input, "failed to resolve host \"" + host + "\": " + ::gai_strerror(rc));
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> guard{found, &::freeaddrinfo};

  std::unique_ptr<ModbusSlave> s{new ModbusSlave(device, unit)};
  s->tcp_ = std::make_unique<Tcp>();
  s->tcp_->limits = limits;
  std::string last_error = "no address";
  for (const addrinfo* ai = found; ai != nullptr; ai = ai->ai_next) {
    const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      last_error = errno_text(errno);
      continue;
    }
    const int yes = 1;
    (void)::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, ai->ai_addr, ai->ai_addrlen) != 0 || ::listen(fd, std::max(limits.backlog, 1)) != 0) {
      last_error = errno_text(errno);
      ::close(fd);
      continue;
    }
    s->tcp_->listen_fd = fd;
    break;
  }
  if (s->tcp_->listen_fd < 0) return fail("failed to listen on " + where + ": " + last_error);
  s->address_ = bound_address(s->tcp_->listen_fd, s->port_);
  return s;
}

Result<std::unique_ptr<ModbusSlave>> ModbusSlave::rtu(const SerialLine& line, ModbusDevice& device, std::uint8_t unit) {
  if (line.parity != 'N' && line.parity != 'E' && line.parity != 'O')
    return fail(ErrorKind::invalid_input,
                "failed to open " + line.device + ": parity '" + std::string(1, line.parity) + "', expected N, E or O");
  std::unique_ptr<ModbusSlave> s{new ModbusSlave(device, unit)};
  s->rtu_ = std::make_unique<Rtu>();
  s->address_ = line.device;
  s->rtu_->ctx = modbus_new_rtu(line.device.c_str(), line.baud, line.parity, 8, line.stop_bits);
  if (s->rtu_->ctx == nullptr)
    return fail("failed to create modbus rtu context for " + line.device + ": " + modbus_strerror(errno));
  if (modbus_set_slave(s->rtu_->ctx, unit) != 0)
    return fail("failed to set rtu slave id " + std::to_string(unit) + ": " + modbus_strerror(errno));
  if (modbus_connect(s->rtu_->ctx) != 0) return fail("failed to open " + line.device + ": " + modbus_strerror(errno));
  // libmodbus 3.1.6 waits for the rest of a frame with select(): an fd past FD_SETSIZE would overflow it.
  if (modbus_get_socket(s->rtu_->ctx) >= FD_SETSIZE)
    return fail("failed to open " + line.device + ": fd above FD_SETSIZE (libmodbus select limit)");
  return s;
}

Result<int> ModbusSlave::poll(std::chrono::milliseconds timeout) {
  return tcp_ ? poll_tcp(timeout) : poll_rtu(timeout);
}

Bytes ModbusSlave::answer(std::uint8_t unit, std::span<const std::uint8_t> pdu) {
  Bytes reply;
  if (tcp_ && unit != unit_ && unit != 0 && unit != 0xFF) reply = exception_pdu(pdu[0], kGatewayTargetFailed);
  else reply = answer_pdu(device_, pdu);
  if (is_exception(reply)) ++exceptions_;
  return reply;
}

Result<int> ModbusSlave::poll_tcp(std::chrono::milliseconds timeout) {
  Tcp& t = *tcp_;
  const auto now = Steady::now();
  // Wake up for the earliest partial-frame deadline as well.
  auto wait = timeout;
  for (const Tcp::Client& c : t.clients) {
    if (!c.partial_since) continue;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*c.partial_since + t.limits.frame_timeout - now);
    wait = std::clamp(left + std::chrono::milliseconds{1}, std::chrono::milliseconds{0}, wait);
  }
  std::vector<pollfd> fds;
  fds.reserve(t.clients.size() + 1);
  fds.push_back({t.listen_fd, POLLIN, 0});
  for (const Tcp::Client& c : t.clients)
    fds.push_back({c.fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
  const int n = ::poll(fds.data(), fds.size(), static_cast<int>(wait.count()));
  if (n < 0) {
    if (errno == EINTR) return 0;
    return fail(std::string("failed to wait for modbus requests on ") + address_ + ": " + errno_text(errno));
  }
  if ((fds[0].revents & (POLLERR | POLLNVAL)) != 0)
    return fail("failed to accept modbus clients on " + address_ + ": the listening socket broke");

  int answered = 0;
  const auto later = Steady::now();
  std::vector<bool> drop(t.clients.size(), false);
  for (std::size_t i = 0; i < t.clients.size(); ++i) {
    Tcp::Client& c = t.clients[i];
    const short ev = fds[i + 1].revents;
    if ((ev & (POLLERR | POLLNVAL)) != 0) {
      drop[i] = true;
      continue;
    }
    if ((ev & (POLLIN | POLLHUP)) != 0) {
      std::uint8_t chunk[4096];
      const ssize_t got = ::recv(c.fd, chunk, sizeof chunk, 0);
      if (got == 0 || (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        drop[i] = true;
        continue;
      }
      if (got > 0) c.in.insert(c.in.end(), chunk, chunk + got);
    }
    bool consumed = false;
    while (!drop[i]) {
      const MbapSplit split = split_mbap(c.in);
      if (split.status == MbapStatus::need_more) break;
      if (split.status == MbapStatus::bad_length) {
        drop[i] = true;  // no way to find the next frame in this stream
        break;
      }
      if (split.status == MbapStatus::frame) {
        const std::span<const std::uint8_t> pdu{c.in.data() + kMbapHeader, split.size - kMbapHeader};
        const Bytes reply = answer(split.header.unit, pdu);
        const Bytes frame = mbap_frame(split.header, reply);
        c.out.insert(c.out.end(), frame.begin(), frame.end());
        ++answered;
      }
      c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(split.size));
      consumed = true;
    }
    if (c.in.empty()) c.partial_since.reset();
    else if (consumed || !c.partial_since) c.partial_since = later;
    if (c.partial_since && later - *c.partial_since > t.limits.frame_timeout) drop[i] = true;
    while (!drop[i] && !c.out.empty()) {
      const ssize_t sent = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      if (sent < 0) {
        if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) drop[i] = true;
        break;
      }
      c.out.erase(c.out.begin(), c.out.begin() + sent);
    }
    if (c.out.size() > t.limits.max_pending_reply) drop[i] = true;
  }
  for (std::size_t i = t.clients.size(); i-- > 0;) {
    if (!drop[i]) continue;
    ::close(t.clients[i].fd);
    t.clients.erase(t.clients.begin() + static_cast<std::ptrdiff_t>(i));
  }

  if ((fds[0].revents & POLLIN) != 0) {
    for (;;) {
      const int fd = ::accept4(t.listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) break;  // EAGAIN: all accepted; anything else (EMFILE, ECONNABORTED): next round
      if (t.clients.size() >= t.limits.max_clients) {
        ::close(fd);
        continue;
      }
      t.clients.push_back(Tcp::Client{fd, {}, {}, std::nullopt});
    }
  }
  return answered;
}

Result<int> ModbusSlave::poll_rtu(std::chrono::milliseconds timeout) {
  modbus_t* ctx = rtu_->ctx;
  pollfd pfd{modbus_get_socket(ctx), POLLIN, 0};
  const int n = ::poll(&pfd, 1, static_cast<int>(timeout.count()));
  if (n < 0) {
    if (errno == EINTR) return 0;
    return fail(std::string("failed to wait for modbus requests on ") + address_ + ": " + errno_text(errno));
  }
  if (n == 0) return 0;
  const int rc = modbus_receive(ctx, rtu_->query.data());
  if (rc < 0) {
    // A garbled frame, a CRC error or a closed pty peer: flush, and do not spin on a dead line.
    modbus_flush(ctx);
    std::this_thread::sleep_for(std::chrono::milliseconds{20});
    return 0;
  }
  if (rc < 4) return 0;  // 0: a frame for another unit (libmodbus filters it)
  const std::uint8_t unit = rtu_->query[0];
  const std::span<const std::uint8_t> pdu{rtu_->query.data() + 1, static_cast<std::size_t>(rc - 3)};  // less CRC
  const Bytes reply = answer(unit, pdu);
  if (unit == 0 || reply.empty()) return 0;  // broadcasts are applied and never answered
  Bytes raw{unit};
  raw.insert(raw.end(), reply.begin(), reply.end());
  (void)modbus_send_raw_request(ctx, raw.data(), static_cast<int>(raw.size()));
  return 1;
}

}  // namespace ae::sim
