// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/recording_links.h"

#include <cstdio>

namespace ae::controller {

namespace {

using Calls = std::shared_ptr<std::vector<RecordedCall>>;
using HidReplies = std::shared_ptr<std::vector<Bytes>>;
using RegReplies = std::shared_ptr<std::vector<std::vector<std::uint16_t>>>;
using BitReplies = std::shared_ptr<std::vector<Bits>>;

RecordedCall call(RecordedCall::Op op, Bytes bytes) {
  RecordedCall c;
  c.op = op;
  c.bytes = std::move(bytes);
  return c;
}

Result<Bytes> pop(const HidReplies& q) {
  if (q->empty()) return fail("no reply (nothing is sent)");
  Bytes b = std::move(q->front());
  q->erase(q->begin());
  return b;
}

class RecordingHid final : public HidLink {
 public:
  RecordingHid(Calls c, HidReplies r) : calls_{std::move(c)}, replies_{std::move(r)} {}
  Status send_feature(std::span<const std::uint8_t> report) override {
    calls_->push_back(call(RecordedCall::Op::hid_feature, Bytes(report.begin(), report.end())));
    return ok();
  }
  Result<Bytes> get_feature(std::uint8_t id, std::size_t size) override {
    RecordedCall c = call(RecordedCall::Op::hid_get_feature, Bytes{id});
    c.size = size;
    calls_->push_back(c);
    return pop(replies_);
  }
  Status send_output(std::span<const std::uint8_t> report) override {
    calls_->push_back(call(RecordedCall::Op::hid_output, Bytes(report.begin(), report.end())));
    return ok();
  }
  Result<Bytes> read_input(std::size_t size, std::chrono::milliseconds /*timeout*/) override {
    RecordedCall c = call(RecordedCall::Op::hid_read, {});
    c.size = size;
    calls_->push_back(c);
    return pop(replies_);
  }

 private:
  Calls calls_;
  HidReplies replies_;
};

class RecordingUsb final : public UsbLink {
 public:
  RecordingUsb(Calls c, HidReplies r) : calls_{std::move(c)}, replies_{std::move(r)} {}
  Status control_out(const ControlSetup& setup, std::span<const std::uint8_t> data) override {
    RecordedCall c = call(RecordedCall::Op::usb_control_out, Bytes(data.begin(), data.end()));
    c.setup = setup;
    calls_->push_back(c);
    return ok();
  }
  Result<Bytes> control_in(const ControlSetup& setup, std::uint16_t length) override {
    RecordedCall c = call(RecordedCall::Op::usb_control_in, {});
    c.setup = setup;
    c.size = length;
    calls_->push_back(c);
    return pop(replies_);
  }

 private:
  Calls calls_;
  HidReplies replies_;
};

class RecordingModbus final : public ModbusLink {
 public:
  RecordingModbus(Calls c, RegReplies r, BitReplies b)
      : calls_{std::move(c)}, replies_{std::move(r)}, bit_replies_{std::move(b)} {}
  Result<Bits> read_coils(std::uint16_t address, std::uint16_t count) override {
    return read_bits(RecordedCall::Op::modbus_read_coils, address, count);
  }
  Result<Bits> read_discrete_inputs(std::uint16_t address, std::uint16_t count) override {
    return read_bits(RecordedCall::Op::modbus_read_discrete, address, count);
  }
  Result<Registers> read_holding(std::uint16_t address, std::uint16_t count) override {
    return read(RecordedCall::Op::modbus_read_holding, address, count);
  }
  Result<Registers> read_input(std::uint16_t address, std::uint16_t count) override {
    return read(RecordedCall::Op::modbus_read_input, address, count);
  }
  Status write_holding(std::uint16_t address, std::span<const std::uint16_t> values) override {
    RecordedCall c = call(RecordedCall::Op::modbus_write_holding, {});
    c.address = address;
    c.registers.assign(values.begin(), values.end());
    calls_->push_back(c);
    return ok();
  }
  Status write_single(std::uint16_t address, std::uint16_t value) override {
    RecordedCall c = call(RecordedCall::Op::modbus_write_single, {});
    c.address = address;
    c.registers = {value};
    calls_->push_back(c);
    return ok();
  }

 private:
  Result<Registers> read(RecordedCall::Op op, std::uint16_t address, std::uint16_t count) {
    RecordedCall c = call(op, {});
    c.address = address;
    c.size = count;
    calls_->push_back(c);
    if (replies_->empty()) return fail("no reply (nothing is sent)");
    Registers r = std::move(replies_->front());
    replies_->erase(replies_->begin());
    return r;
  }
  Result<Bits> read_bits(RecordedCall::Op op, std::uint16_t address, std::uint16_t count) {
    RecordedCall c = call(op, {});
    c.address = address;
    c.size = count;
    calls_->push_back(c);
    if (bit_replies_->empty()) return fail("no reply (nothing is sent)");
    Bits b = std::move(bit_replies_->front());
    bit_replies_->erase(bit_replies_->begin());
    return b;
  }
  Calls calls_;
  RegReplies replies_;
  BitReplies bit_replies_;
};

class RecordingDmx final : public DmxLink {
 public:
  RecordingDmx(Calls c, std::uint32_t universe) : calls_{std::move(c)}, universe_{universe} {}
  Status set_channels(std::uint16_t first, std::span<const std::uint8_t> values) override {
    RecordedCall c = call(RecordedCall::Op::dmx_set, Bytes(values.begin(), values.end()));
    c.address = first;
    c.universe = universe_;
    calls_->push_back(c);
    return ok();
  }

 private:
  Calls calls_;
  std::uint32_t universe_;
};

std::string hex16(std::uint16_t v) {
  char s[8];
  std::snprintf(s, sizeof s, "%04x", v);
  return s;
}

std::string hex8(std::uint8_t v) {
  char s[4];
  std::snprintf(s, sizeof s, "%02x", v);
  return s;
}

std::string join(const std::vector<std::uint16_t>& regs) {
  std::string out;
  for (std::size_t i = 0; i < regs.size(); ++i) out += (i ? " " : "") + std::to_string(regs[i]);
  return out;
}

}  // namespace

std::string describe(const RecordedCall& c) {
  const auto setup = [&] {
    return hex8(c.setup.request_type) + " " + hex8(c.setup.request) + " " + hex16(c.setup.value) + " " +
           hex16(c.setup.index);
  };
  switch (c.op) {
    case RecordedCall::Op::hid_feature: return "feature " + to_hex(c.bytes);
    case RecordedCall::Op::hid_get_feature:
      return "get_feature " + to_hex(c.bytes) + " (" + std::to_string(c.size) + " bytes)";
    case RecordedCall::Op::hid_output: return "output " + to_hex(c.bytes);
    case RecordedCall::Op::hid_read: return "read_input (" + std::to_string(c.size) + " bytes)";
    case RecordedCall::Op::usb_control_out:
      return "control_out " + setup() + (c.bytes.empty() ? "" : " " + to_hex(c.bytes));
    case RecordedCall::Op::usb_control_in: return "control_in " + setup() + " (" + std::to_string(c.size) + " bytes)";
    case RecordedCall::Op::modbus_read_holding:
      return "fc03 read " + std::to_string(c.address) + " count " + std::to_string(c.size);
    case RecordedCall::Op::modbus_read_input:
      return "fc04 read " + std::to_string(c.address) + " count " + std::to_string(c.size);
    case RecordedCall::Op::modbus_read_coils:
      return "fc01 read " + std::to_string(c.address) + " count " + std::to_string(c.size);
    case RecordedCall::Op::modbus_read_discrete:
      return "fc02 read " + std::to_string(c.address) + " count " + std::to_string(c.size);
    case RecordedCall::Op::dmx_set:
      return "dmx " + std::to_string(c.universe) + "/" + std::to_string(c.address) + " = " + to_hex(c.bytes);
    case RecordedCall::Op::modbus_write_holding:
      return "fc16 write " + std::to_string(c.address) + " = " + join(c.registers);
    case RecordedCall::Op::modbus_write_single:
      return "fc06 write " + std::to_string(c.address) + " = " + join(c.registers);
  }
  return "?";
}

Result<Opened<HidLink>> RecordingLinks::open_hid(const HidTarget& /*target*/, const std::string& /*name*/) {
  ++opens_;
  return Opened<HidLink>{std::make_unique<RecordingHid>(calls_, hid_replies_)};
}

Result<Opened<UsbLink>> RecordingLinks::open_usb(const UsbTarget& /*target*/, const std::string& /*name*/) {
  ++opens_;
  return Opened<UsbLink>{std::make_unique<RecordingUsb>(calls_, hid_replies_)};
}

Result<Opened<ModbusLink>> RecordingLinks::open_modbus(const ModbusEndpoint& /*endpoint*/,
                                                       const std::string& /*name*/) {
  ++opens_;
  return Opened<ModbusLink>{std::make_unique<RecordingModbus>(calls_, modbus_replies_, bit_replies_)};
}

Result<Opened<DmxLink>> RecordingLinks::open_ola(const OlaTarget& target, const std::string& /*name*/) {
  ++opens_;
  return Opened<DmxLink>{std::make_unique<RecordingDmx>(calls_, target.universe)};
}

}  // namespace ae::controller
