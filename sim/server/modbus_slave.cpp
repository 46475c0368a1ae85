// SPDX-License-Identifier: GPL-2.0-or-later
#include "sim/devices/modbus_slave.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include <arpa/inet.h>
#include <modbus.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

namespace ae::sim {

struct ModbusSlave::Context {
  modbus_t* ctx = nullptr;
  modbus_mapping_t* mapping = nullptr;
  std::vector<std::uint8_t> query = std::vector<std::uint8_t>(MODBUS_MAX_ADU_LENGTH);
  ~Context() {
    if (mapping != nullptr) modbus_mapping_free(mapping);
    if (ctx != nullptr) {
      modbus_close(ctx);
      modbus_free(ctx);
    }
  }
};

namespace {

std::string errno_text() { return modbus_strerror(errno); }

constexpr int kTcpHeader = 7;  // MBAP header length
constexpr std::uint8_t kGatewayTargetFailed = 0x0B;

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

}  // namespace

ModbusSlave::ModbusSlave(ModbusDevice& device, std::uint8_t unit)
    : device_{device}, unit_{unit}, ctx_{std::make_unique<Context>()} {}

ModbusSlave::~ModbusSlave() {
  for (int fd : clients_) ::close(fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

Result<std::unique_ptr<ModbusSlave>> ModbusSlave::tcp(const std::string& host, int port, ModbusDevice& device,
                                                      std::uint8_t unit) {
  const std::string where = host + ":" + std::to_string(port);
  std::unique_ptr<ModbusSlave> s{new ModbusSlave(device, unit)};
  s->ctx_->ctx = modbus_new_tcp(host.c_str(), port);
  if (s->ctx_->ctx == nullptr) return fail("failed to create modbus tcp context for " + where + ": " + errno_text());
  s->ctx_->mapping = modbus_mapping_new(0, 0, 65535, 65535);
  if (s->ctx_->mapping == nullptr) return fail("failed to allocate the modbus register mapping: " + errno_text());
  s->listen_fd_ = modbus_tcp_listen(s->ctx_->ctx, 8);
  if (s->listen_fd_ < 0) return fail("failed to listen on " + where + ": " + errno_text());
  if (s->listen_fd_ >= FD_SETSIZE) return fail("failed to listen on " + where + ": socket fd above FD_SETSIZE (select limit)");
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (::getsockname(s->listen_fd_, static_cast<sockaddr*>(static_cast<void*>(&addr)), &len) == 0) s->port_ = ntohs(addr.sin_port);
  return s;
}

Result<std::unique_ptr<ModbusSlave>> ModbusSlave::rtu(const SerialLine& line, ModbusDevice& device, std::uint8_t unit) {
  if (line.parity != 'N' && line.parity != 'E' && line.parity != 'O')
    return fail("failed to open " + line.device + ": parity '" + std::string(1, line.parity) + "', expected N, E or O");
  std::unique_ptr<ModbusSlave> s{new ModbusSlave(device, unit)};
  s->rtu_ = true;
  s->ctx_->ctx = modbus_new_rtu(line.device.c_str(), line.baud, line.parity, 8, line.stop_bits);
  if (s->ctx_->ctx == nullptr) return fail("failed to create modbus rtu context for " + line.device + ": " + errno_text());
  s->ctx_->mapping = modbus_mapping_new(0, 0, 65535, 65535);
  if (s->ctx_->mapping == nullptr) return fail("failed to allocate the modbus register mapping: " + errno_text());
  if (modbus_set_slave(s->ctx_->ctx, unit) != 0) return fail("failed to set rtu slave id " + std::to_string(unit) + ": " + errno_text());
  if (modbus_connect(s->ctx_->ctx) != 0) return fail("failed to open " + line.device + ": " + errno_text());
  const int fd = modbus_get_socket(s->ctx_->ctx);
  if (fd >= FD_SETSIZE) return fail("failed to open " + line.device + ": fd above FD_SETSIZE (select limit)");
  return s;
}

Result<int> ModbusSlave::poll(std::chrono::milliseconds timeout) {
  fd_set readable;
  FD_ZERO(&readable);
  int max_fd = -1;
  auto watch = [&](int fd) {
    FD_SET(fd, &readable);
    max_fd = std::max(max_fd, fd);
  };
  if (rtu_) {
    watch(modbus_get_socket(ctx_->ctx));
  } else {
    watch(listen_fd_);
    for (int fd : clients_) watch(fd);
  }
  timeval tv{};
  tv.tv_sec = static_cast<long>(timeout.count() / 1000);
  tv.tv_usec = static_cast<long>((timeout.count() % 1000) * 1000);
  const int n = ::select(max_fd + 1, &readable, nullptr, nullptr, &tv);
  if (n < 0) {
    if (errno == EINTR) return 0;
    return fail(std::string("failed to wait for modbus requests: ") + std::strerror(errno));
  }
  if (n == 0) return 0;

  int answered = 0;
  if (rtu_) {
    const int rc = modbus_receive(ctx_->ctx, ctx_->query.data());
    if (rc > 0) {
      if (answer(rc)) ++answered;
    } else if (rc < 0) {
      // A garbled frame, a CRC error or a closed pty peer: flush, and do not spin on a dead line.
      modbus_flush(ctx_->ctx);
      std::this_thread::sleep_for(std::chrono::milliseconds{20});
    }
    return answered;
  }

  if (FD_ISSET(listen_fd_, &readable)) {
    int server = listen_fd_;
    const int fd = modbus_tcp_accept(ctx_->ctx, &server);
    if (fd >= FD_SETSIZE) {
      ::close(fd);  // beyond select()'s reach (libmodbus 3.1.6 would overflow its fd_set)
    } else if (fd >= 0) {
      clients_.push_back(fd);
    }
  }
  for (auto it = clients_.begin(); it != clients_.end();) {
    const int fd = *it;
    if (!FD_ISSET(fd, &readable)) {
      ++it;
      continue;
    }
    modbus_set_socket(ctx_->ctx, fd);
    const int rc = modbus_receive(ctx_->ctx, ctx_->query.data());
    bool keep = rc >= 0;
    if (rc > 0) {
      keep = answer(rc);
      ++answered;
    }
    if (!keep) {
      ::close(fd);
      it = clients_.erase(it);
    } else {
      ++it;
    }
  }
  return answered;
}

bool ModbusSlave::answer(int length) {
  modbus_t* ctx = ctx_->ctx;
  const std::uint8_t* q = ctx_->query.data();
  const int hl = modbus_get_header_length(ctx);
  const int tail = rtu_ ? 2 : 0;  // CRC
  auto exception = [&](std::uint8_t code) {
    ++exceptions_;
    return modbus_reply_exception(ctx, q, code) >= 0;
  };
  if (length < hl + 1 + tail) return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
  const std::uint8_t unit = q[hl - 1];
  const bool broadcast = rtu_ && unit == 0;
  if (!rtu_ && unit != unit_ && unit != 0 && unit != 0xFF) return exception(kGatewayTargetFailed);
  const std::uint8_t function = q[hl];
  const int pdu = length - hl - tail;  // function code + data

  ModbusException e = ModbusException::illegal_function;
  switch (function) {
    case MODBUS_FC_READ_HOLDING_REGISTERS:
    case MODBUS_FC_READ_INPUT_REGISTERS: {
      if (pdu != 5) return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
      const std::uint16_t address = be16(q + hl + 1), count = be16(q + hl + 3);
      const bool holding = function == MODBUS_FC_READ_HOLDING_REGISTERS;
      Registers values;
      e = device_.read_registers(holding ? RegisterTable::holding : RegisterTable::input, address, count, values);
      if (e == ModbusException::none) {
        std::uint16_t* bank = holding ? ctx_->mapping->tab_registers : ctx_->mapping->tab_input_registers;
        const int size = holding ? ctx_->mapping->nb_registers : ctx_->mapping->nb_input_registers;
        if (address + count > size) return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
        std::copy(values.begin(), values.end(), bank + address);
      }
      break;
    }
    case MODBUS_FC_WRITE_SINGLE_REGISTER: {
      if (pdu != 5) return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
      const std::uint16_t v[1] = {be16(q + hl + 3)};
      e = device_.write_registers(be16(q + hl + 1), v, true);
      break;
    }
    case MODBUS_FC_WRITE_MULTIPLE_REGISTERS: {
      if (pdu < 6) return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
      const std::uint16_t address = be16(q + hl + 1), count = be16(q + hl + 3);
      const int bytes = q[hl + 5];
      if (count == 0 || count > ModbusDevice::kMaxWrite || bytes != 2 * count || pdu != 6 + bytes)
        return exception(MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
      std::vector<std::uint16_t> values(count);
      for (int i = 0; i < count; ++i) values[static_cast<std::size_t>(i)] = be16(q + hl + 6 + 2 * i);
      e = device_.write_registers(address, values, false);
      break;
    }
    default:
      break;
  }
  if (broadcast) return true;  // RTU broadcasts are applied and never answered
  if (e != ModbusException::none) return exception(static_cast<std::uint8_t>(e));
  return modbus_reply(ctx, q, length, ctx_->mapping) >= 0;
}

}  // namespace ae::sim
