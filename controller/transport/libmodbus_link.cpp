// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/transport/libmodbus_link.h"

#include <modbus/modbus.h>
#include <netdb.h>
#include <sys/select.h>
#include <sys/socket.h>

#include <cerrno>

namespace ae::controller {

namespace {

constexpr std::uint16_t kMaxReadRegisters = 125;   // MODBUS_MAX_READ_REGISTERS
constexpr std::uint16_t kMaxWriteRegisters = 123;  // MODBUS_MAX_WRITE_REGISTERS
constexpr std::uint16_t kMaxReadBits = 2000;       // MODBUS_MAX_READ_BITS

std::string registers_phrase(std::size_t count, std::uint16_t address, const char* kind) {
  return std::to_string(count) + " " + kind + (count == 1 ? " register" : " registers") + " at " +
         std::to_string(address);
}

// libmodbus resolves the host inside modbus_connect() and reports a failed look-up as
// "Connection refused"; resolve first so the error says what happened.
Status resolve_host(const std::string& host, std::uint16_t port, const std::string& name) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found);
  if (found != nullptr) ::freeaddrinfo(found);
  if (rc == 0) return ok();
  const ErrorKind kind = rc == EAI_AGAIN ? ErrorKind::timeout : rc == EAI_SYSTEM ? ErrorKind::io : ErrorKind::not_found;
  return fail(kind, "failed to connect to " + name + ": cannot resolve host \"" + host + "\": " + ::gai_strerror(rc));
}

}  // namespace

ErrorKind modbus_error_kind(int err) {
  if (err >= EMBXILFUN && err <= EMBXGTAR) return ErrorKind::invalid_input;
  if (err == ETIMEDOUT || err == EAGAIN) return ErrorKind::timeout;
  if (err == EMBBADCRC || err == EMBBADDATA || err == EMBBADEXC || err == EMBUNKEXC || err == EMBMDATA ||
      err == EMBBADSLAVE)
    return ErrorKind::io;
  return ErrorKind::device_gone;
}

std::string modbus_reason(int err) {
  std::string kind;
  switch (modbus_error_kind(err)) {
    case ErrorKind::invalid_input: kind = "exception response"; break;
    case ErrorKind::timeout: kind = "timeout"; break;
    case ErrorKind::io: kind = "malformed reply"; break;
    default: kind = "connection lost"; break;
  }
  return std::string(modbus_strerror(err)) + " (" + kind + ")";
}

Result<std::unique_ptr<LibmodbusLink>> LibmodbusLink::create(const ModbusEndpoint& e, std::string name) {
  const std::string what = "failed to set up " + name;
  if (e.unit < 0 || e.unit > 255)
    return fail(ErrorKind::invalid_input, what + ": unit " + std::to_string(e.unit) + " is not in 0-255");
  modbus_t* ctx = nullptr;
  if (e.kind == ModbusEndpoint::Kind::tcp) {
    const std::string port = std::to_string(e.port);
    ctx = modbus_new_tcp_pi(e.host.c_str(), port.c_str());
  } else {
    if (e.parity != 'N' && e.parity != 'E' && e.parity != 'O')
      return fail(ErrorKind::invalid_input, what + ": parity must be N, E or O");
    ctx = modbus_new_rtu(e.device.c_str(), e.baud, e.parity, e.data_bits, e.stop_bits);
  }
  if (ctx == nullptr) return fail(what + ": " + modbus_strerror(errno));
  auto link = std::unique_ptr<LibmodbusLink>(new LibmodbusLink(ctx, e, std::move(name)));
  // We reconnect ourselves, on the writer's schedule (devices.md §6.2).
  if (modbus_set_error_recovery(ctx, MODBUS_ERROR_RECOVERY_NONE) != 0 || modbus_set_slave(ctx, e.unit) != 0)
    return fail(what + ": " + modbus_strerror(errno));
  const auto to_sec_usec = [](std::chrono::milliseconds ms) {
    return std::pair<std::uint32_t, std::uint32_t>{std::uint32_t(ms.count() / 1000),
                                                   std::uint32_t((ms.count() % 1000) * 1000)};
  };
  const auto [rs, rus] = to_sec_usec(e.response_timeout);
  const auto [bs, bus] = to_sec_usec(e.byte_timeout);
  if (modbus_set_response_timeout(ctx, rs, rus) != 0 || modbus_set_byte_timeout(ctx, bs, bus) != 0)
    return fail(what + ": invalid timeouts: " + modbus_strerror(errno));
  return link;
}

LibmodbusLink::LibmodbusLink(modbus_t* ctx, ModbusEndpoint endpoint, std::string name)
    : ctx_{ctx}, endpoint_{std::move(endpoint)}, name_{std::move(name)} {}

LibmodbusLink::~LibmodbusLink() {
  close();
  modbus_free(ctx_);
}

Status LibmodbusLink::connect() {
  close();
  if (endpoint_.kind == ModbusEndpoint::Kind::tcp)
    if (Status resolved = resolve_host(endpoint_.host, endpoint_.port, name_); !resolved) return resolved;
  if (modbus_connect(ctx_) != 0) {
    const int err = errno;
    return fail(modbus_error_kind(err), "failed to connect to " + name_ + ": " + modbus_strerror(err));
  }
  // libmodbus 3.1.6 waits with select(): an fd >= FD_SETSIZE would overflow its fd_set (fixed 3.1.12).
  const int fd = modbus_get_socket(ctx_);
  if (fd >= FD_SETSIZE) {
    modbus_close(ctx_);
    return fail("failed to connect to " + name_ + ": file descriptor " + std::to_string(fd) +
                " is above the select() limit of libmodbus 3.1.6 (" + std::to_string(FD_SETSIZE) + ")");
  }
  if (endpoint_.kind == ModbusEndpoint::Kind::rtu) (void)modbus_flush(ctx_);
  connected_ = true;
  return ok();
}

void LibmodbusLink::close() {
  if (connected_) modbus_close(ctx_);
  connected_ = false;
}

Error LibmodbusLink::call_error(const std::string& what, int err) {
  const ErrorKind kind = modbus_error_kind(err);
  if (kind != ErrorKind::invalid_input) close();
  return fail(kind, "failed to " + what + " " + name_ + ": " + modbus_reason(err));
}

Result<Registers> LibmodbusLink::read(bool holding, std::uint16_t address, std::uint16_t count) {
  const std::string what = "read " + registers_phrase(count, address, holding ? "holding" : "input") + " from";
  if (count == 0 || count > kMaxReadRegisters)
    return fail(ErrorKind::invalid_input,
                "failed to " + what + " " + name_ + ": count must be 1-" + std::to_string(kMaxReadRegisters));
  if (!connected_) return fail(ErrorKind::device_gone, "failed to " + what + " " + name_ + ": not connected");
  Registers out(count, 0);
  errno = 0;
  const int n = holding ? modbus_read_registers(ctx_, address, count, out.data())
                        : modbus_read_input_registers(ctx_, address, count, out.data());
  if (n < 0) return call_error(what, errno);
  if (n != count) {
    close();
    return fail(ErrorKind::io, "failed to " + what + " " + name_ + ": reply holds " + std::to_string(n) + " registers");
  }
  return out;
}

Result<Registers> LibmodbusLink::read_holding(std::uint16_t address, std::uint16_t count) {
  return read(true, address, count);
}

Result<Registers> LibmodbusLink::read_input(std::uint16_t address, std::uint16_t count) {
  return read(false, address, count);
}

Result<Bits> LibmodbusLink::read_bits(bool coils, std::uint16_t address, std::uint16_t count) {
  const std::string what = "read " + std::to_string(count) + (coils ? " coils" : " discrete inputs") + " at " +
                           std::to_string(address) + " from";
  if (count == 0 || count > kMaxReadBits)
    return fail(ErrorKind::invalid_input,
                "failed to " + what + " " + name_ + ": count must be 1-" + std::to_string(kMaxReadBits));
  if (!connected_) return fail(ErrorKind::device_gone, "failed to " + what + " " + name_ + ": not connected");
  std::vector<std::uint8_t> raw(count, 0);
  errno = 0;
  const int n = coils ? modbus_read_bits(ctx_, address, count, raw.data())
                      : modbus_read_input_bits(ctx_, address, count, raw.data());
  if (n < 0) return call_error(what, errno);
  if (n != count) {
    close();
    return fail(ErrorKind::io, "failed to " + what + " " + name_ + ": reply holds " + std::to_string(n) + " bits");
  }
  Bits out(count, false);
  for (std::size_t i = 0; i < raw.size(); ++i) out[i] = raw[i] != 0;
  return out;
}

Result<Bits> LibmodbusLink::read_coils(std::uint16_t address, std::uint16_t count) {
  return read_bits(true, address, count);
}

Result<Bits> LibmodbusLink::read_discrete_inputs(std::uint16_t address, std::uint16_t count) {
  return read_bits(false, address, count);
}

Status LibmodbusLink::write_holding(std::uint16_t address, std::span<const std::uint16_t> values) {
  const std::string what = "write " + registers_phrase(values.size(), address, "holding") + " to";
  if (values.empty() || values.size() > kMaxWriteRegisters)
    return fail(ErrorKind::invalid_input,
                "failed to " + what + " " + name_ + ": count must be 1-" + std::to_string(kMaxWriteRegisters));
  if (!connected_) return fail(ErrorKind::device_gone, "failed to " + what + " " + name_ + ": not connected");
  errno = 0;
  const int n = modbus_write_registers(ctx_, address, int(values.size()), values.data());
  if (n < 0) return call_error(what, errno);
  if (n != int(values.size())) {
    close();
    return fail(ErrorKind::io,
                "failed to " + what + " " + name_ + ": unit confirmed " + std::to_string(n) + " registers");
  }
  return ok();
}

Status LibmodbusLink::write_single(std::uint16_t address, std::uint16_t value) {
  const std::string what = "write holding register " + std::to_string(address) + " to";
  if (!connected_) return fail(ErrorKind::device_gone, "failed to " + what + " " + name_ + ": not connected");
  errno = 0;
  if (modbus_write_register(ctx_, address, value) < 0) return call_error(what, errno);
  return ok();
}

}  // namespace ae::controller
