// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/devices/button.h"

#include <charconv>

#include "controller/devices/address.h"

namespace ae::controller {

namespace {

std::optional<std::uint16_t> parse_index(std::string_view s) {
  unsigned v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || v > 65535) return std::nullopt;
  return static_cast<std::uint16_t>(v);
}

std::string trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\n')) text.remove_suffix(1);
  return std::string(text);
}

Result<ButtonAddress> parse_inner(const std::string& text) {
  auto parts = parse_modbus_parts(text);
  if (!parts) return parts.error();
  ButtonAddress b;
  b.text = text;
  b.endpoint = parts->endpoint;
  auto& opts = parts->options;
  const auto discrete = opts.find("discrete");
  const auto coil = opts.find("coil");
  if (discrete != opts.end() && coil != opts.end())
    return fail("give discrete=N or coil=N, not both (one button per address)");
  if (discrete == opts.end() && coil == opts.end()) return fail("missing ?discrete=N or ?coil=N (the button's input)");
  const auto it = discrete != opts.end() ? discrete : coil;
  const auto index = parse_index(it->second);
  if (!index)
    return fail(it->first + "=" + it->second + " must be a bit address 0-65535 (0-based; mbpoll's reference is N + 1)");
  b.input = discrete != opts.end() ? ButtonAddress::Input::discrete : ButtonAddress::Input::coil;
  b.index = *index;
  opts.erase(it);
  if (!opts.empty()) {
    const std::string key = opts.begin()->first;
    if (key == "map") return fail("unknown option map (a button has no register map; that is a light's address)");
    return fail("unknown option " + key);
  }
  return b;
}

}  // namespace

std::string button_address_forms() {
  return "modbus-tcp://HOST:PORT/UNIT?discrete=N, modbus-tcp://HOST:PORT/UNIT?coil=N, "
         "modbus-rtu:///dev/ttyX?baud=19200&parity=N&unit=1&discrete=N (or &coil=N)";
}

Result<ButtonAddress> parse_button_address(std::string_view text) {
  const std::string t = trimmed(text);
  const std::string what = "failed to parse button address \"" + t + "\"";
  if (t.empty())
    return fail(ErrorKind::invalid_input, what + ": empty (expected one of " + button_address_forms() + ")");
  auto parsed = parse_inner(t);
  if (!parsed)
    return Error{ErrorKind::invalid_input,
                 parsed.error().message() + " (expected one of " + button_address_forms() + ")"}
        .context(what);
  return parsed;
}

std::string display_name(const ButtonAddress& a) {
  const ModbusEndpoint& e = a.endpoint;
  std::string where;
  if (e.kind == ModbusEndpoint::Kind::tcp) {
    const bool v6 = e.host.find(':') != std::string::npos;
    where = "modbus-tcp://" + (v6 ? "[" + e.host + "]" : e.host) + ":" + std::to_string(e.port) + "/" +
            std::to_string(e.unit);
  } else {
    where = "modbus-rtu://" + e.device + "/" + std::to_string(e.unit);
  }
  return where + (a.input == ButtonAddress::Input::discrete ? " discrete " : " coil ") + std::to_string(a.index);
}

const Clock& Button::default_clock() {
  static const SteadyClock clock;
  return clock;
}

Button::Button(ButtonAddress address, LinkProvider& links, const Clock& clock)
    : address_{std::move(address)}, links_{links}, clock_{clock}, name_{display_name(address_)} {}

Status Button::open() {
  const ClockTime now = clock_.now();
  if (now < retry_at_)
    return fail(ErrorKind::device_gone,
                last_open_error_ + " (next attempt in " +
                    std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(retry_at_ - now).count()) +
                    " ms)");
  if (Status s = slot_.reopen(links_.open_modbus(address_.endpoint, name_)); !s) {
    last_open_error_ = "failed to open button " + name_ + ": " + s.error().message();
    retry_at_ = now + backoff_.next();
    return Error{s.error().kind(), last_open_error_};
  }
  backoff_.reset();
  return ok();
}

Result<bool> Button::poll() {
  if (!slot_.is_open())
    if (Status opened = open(); !opened) return opened.error();
  const bool discrete = address_.input == ButtonAddress::Input::discrete;
  auto bits =
      discrete ? slot_.link().read_discrete_inputs(address_.index, 1) : slot_.link().read_coils(address_.index, 1);
  if (!bits) {
    const ErrorKind kind = bits.error().kind();
    if (kind == ErrorKind::device_gone || kind == ErrorKind::timeout || kind == ErrorKind::io) slot_.close();
    return Error{kind, "failed to poll button " + name_ + ": " + bits.error().message()};
  }
  if (bits->size() != 1) {
    slot_.close();
    return fail(ErrorKind::io, "failed to poll button " + name_ + ": the unit answered " +
                                   std::to_string(bits->size()) + " bits for 1");
  }
  return bool{(*bits)[0]};
}

}  // namespace ae::controller
