// SPDX-License-Identifier: GPL-2.0-or-later
// A LinkProvider whose links send nothing and record every call, in order, with its exact
// bytes: `edutainerctl encode` prints them, tests compare them with the encoders' output.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controller/devices/links.h"

namespace ae::controller {

struct RecordedCall {
  enum class Op {
    hid_feature,
    hid_get_feature,
    hid_output,
    hid_read,
    usb_control_out,
    usb_control_in,
    modbus_read_holding,
    modbus_read_input,
    modbus_write_holding,
    modbus_write_single,
    modbus_read_coils,
    modbus_read_discrete,
    dmx_set
  };
  Op op = Op::hid_feature;
  Bytes bytes;                           // HID report / USB data stage
  ControlSetup setup{};                  // USB
  std::uint16_t address = 0;             // Modbus
  std::vector<std::uint16_t> registers;  // Modbus values written
  std::uint32_t universe = 0;            // DMX (address = first channel, bytes = the values)
  std::size_t size = 0;                  // reads: requested size / count
  friend bool operator==(const RecordedCall&, const RecordedCall&) = default;
};

/// One line per call: "feature 01 63 ff 00 00 00 32 00 00", "fc16 write 0 = 0 255 0",
/// "control_out 40 02 0003 0000 ff 00 00".
[[nodiscard]] std::string describe(const RecordedCall& call);

class RecordingLinks final : public LinkProvider {
 public:
  [[nodiscard]] Result<Opened<HidLink>> open_hid(const HidTarget& target, const std::string& name) override;
  [[nodiscard]] Result<Opened<UsbLink>> open_usb(const UsbTarget& target, const std::string& name) override;
  [[nodiscard]] Result<Opened<ModbusLink>> open_modbus(const ModbusEndpoint& endpoint,
                                                       const std::string& name) override;
  [[nodiscard]] Result<Opened<DmxLink>> open_ola(const OlaTarget& target, const std::string& name) override;

  /// Every call on every link opened here, in order (shared with the links).
  [[nodiscard]] const std::vector<RecordedCall>& calls() const { return *calls_; }
  void clear() { calls_->clear(); }
  /// Replies for reads (HID get_feature / read_input, USB control_in, Modbus reads), in order;
  /// a read with no queued reply fails with "no reply (nothing is sent)".
  void queue_reply(Bytes reply) { hid_replies_->push_back(std::move(reply)); }
  void queue_registers(std::vector<std::uint16_t> regs) { modbus_replies_->push_back(std::move(regs)); }
  /// Replies for coil / discrete-input reads (one queue for both), in order.
  void queue_bits(Bits bits) { bit_replies_->push_back(std::move(bits)); }
  int opens() const { return opens_; }

 private:
  std::shared_ptr<std::vector<RecordedCall>> calls_ = std::make_shared<std::vector<RecordedCall>>();
  std::shared_ptr<std::vector<Bytes>> hid_replies_ = std::make_shared<std::vector<Bytes>>();
  std::shared_ptr<std::vector<std::vector<std::uint16_t>>> modbus_replies_ =
      std::make_shared<std::vector<std::vector<std::uint16_t>>>();
  std::shared_ptr<std::vector<Bits>> bit_replies_ = std::make_shared<std::vector<Bits>>();
  int opens_ = 0;
};

}  // namespace ae::controller
