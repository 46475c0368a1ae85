// SPDX-License-Identifier: GPL-2.0-or-later
// A visitor button polled on a Modbus device: a discrete input (FC02, the usual wiring of a
// push button to an I/O module) or a coil (FC01, for modules that latch inputs into coils or a
// PLC that mirrors one). Addresses:
//   modbus-tcp://HOST:PORT/UNIT?discrete=N   or   ...?coil=N          [&timeout=MS]
//   modbus-rtu:///dev/ttyX?baud=19200&parity=N&unit=1&discrete=N     (also data=, stop=, timeout=)
// N is the protocol address, 0-based (mbpoll's 1-based reference is N + 1). A button only
// reads: the caller detects the rising edge (released -> pressed) and debounces if it must.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "common/clock/clock.h"
#include "controller/devices/backoff.h"
#include "controller/devices/links.h"
#include "firmware_iface/core/result.h"
#include "firmware_iface/link/modbus_endpoint.h"

namespace ae::controller {

struct ButtonAddress {
  enum class Input { discrete, coil };
  ModbusEndpoint endpoint;
  Input input = Input::discrete;
  std::uint16_t index = 0;  // 0-based bit address on the unit
  std::string text;         // the address as given, trimmed
};

/// The accepted forms, for help texts and errors.
[[nodiscard]] std::string button_address_forms();

/// Parse a button address. Errors (ErrorKind::invalid_input) name the address and say what is
/// wrong: a missing, negative or too large N (0-65535), both discrete= and coil=, unknown keys
/// (map= included: a button is not a light), and every error of the Modbus part itself.
[[nodiscard]] Result<ButtonAddress> parse_button_address(std::string_view text);

/// "modbus-tcp://127.0.0.1:1502/1 discrete 0", "modbus-rtu:///dev/ttyUSB0/3 coil 2".
[[nodiscard]] std::string display_name(const ButtonAddress& address);

class Button {
 public:
  /// Nothing is opened until the first poll().
  /// @param[in] links  where the Modbus link comes from (must outlive the button)
  /// @param[in] clock  spaces reconnect attempts (backoff 500 ms doubling to 30 s); must outlive
  ///                   the button. The default is a steady clock of its own.
  Button(ButtonAddress address, LinkProvider& links, const Clock& clock = default_clock());

  /// True while the button is pressed (the bit reads 1). Opens the link when needed. A lost
  /// link (ErrorKind device_gone, timeout, io) is closed and reopened by a later poll, after a
  /// backoff during which poll() fails at once without I/O; an exception response (say, no
  /// such input on the unit: invalid_input) keeps the link. Errors name the button.
  [[nodiscard]] Result<bool> poll();

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool is_open() const { return slot_.is_open(); }
  [[nodiscard]] const ButtonAddress& address() const { return address_; }

  /// A steady clock shared by buttons that were given none.
  [[nodiscard]] static const Clock& default_clock();

 private:
  [[nodiscard]] Status open();

  ButtonAddress address_;
  LinkProvider& links_;
  const Clock& clock_;
  std::string name_;
  LinkSlot<ModbusLink> slot_;
  Backoff backoff_;
  ClockTime retry_at_{0};
  std::string last_open_error_;
};

}  // namespace ae::controller
