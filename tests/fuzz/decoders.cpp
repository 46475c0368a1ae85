// SPDX-License-Identifier: GPL-2.0-or-later
#include "tests/fuzz/decoders.h"

#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/devices/blink1/blink1_protocol.h"
#include "firmware_iface/devices/blinkstick/blinkstick_protocol.h"
#include "firmware_iface/devices/config/catalogue.h"
#include "firmware_iface/devices/delcom/delcom_protocol.h"
#include "firmware_iface/devices/edutainer_lamp/edutainer_lamp_protocol.h"
#include "firmware_iface/devices/embrava/embrava_protocol.h"
#include "firmware_iface/devices/kuando/kuando_protocol.h"
#include "firmware_iface/devices/luxafor/luxafor_protocol.h"
#include "firmware_iface/devices/udmx/dmx_fixture.h"
#include "firmware_iface/devices/udmx/udmx_protocol.h"
#include "firmware_iface/modbus_map.h"

namespace ae::fuzz {
namespace {

std::vector<std::uint16_t> as_registers(Input in) {
  std::vector<std::uint16_t> regs;
  for (std::size_t i = 0; i + 1 < in.size(); i += 2) regs.push_back(static_cast<std::uint16_t>((in[i] << 8) | in[i + 1]));
  return regs;
}

// Decode, and if accepted, re-encode and decode again: the value must survive.
template <typename Decode, typename Encode>
void round_trip(Input in, Decode decode, Encode encode) {
  auto first = decode(in);
  if (!first.ok()) {
    require(!first.error().message().empty());
    return;
  }
  const auto bytes = encode(*first);
  auto second = decode(Input(bytes.data(), bytes.size()));
  require(second.ok() && *second == *first);
}

}  // namespace

void blink1_command(Input in) {
  round_trip(in, fw::blink1::decode_command, [](const fw::blink1::Command& c) { return fw::blink1::encode(c); });
}
void blink1_colour_reply(Input in) {
  round_trip(in, fw::blink1::decode_colour_reply, fw::blink1::encode_colour_reply);
}
void blink1_version_reply(Input in) { (void)fw::blink1::decode_version_reply(in); }

void blinkstick_command(Input in) {
  round_trip(in, fw::blinkstick::decode_command, [](const fw::blinkstick::Command& c) {
    auto b = fw::blinkstick::encode(c);
    require(b.ok());
    return *b;
  });
}
void blinkstick_replies(Input in) {
  (void)fw::blinkstick::decode_colour_reply(in);
  (void)fw::blinkstick::decode_mode_reply(in);
  (void)fw::blinkstick::decode_led_count_reply(in);
}

void luxafor_command(Input in) {
  round_trip(in, fw::luxafor::decode_command, [](const fw::luxafor::Command& c) { return fw::luxafor::encode(c); });
}

void kuando_report(Input in) {
  round_trip(in, fw::kuando::decode_report, [](const fw::kuando::Report& r) { return fw::kuando::encode(r); });
}

void embrava_command(Input in) {
  round_trip(in, fw::embrava::decode_command, [](const fw::embrava::Command& c) { return fw::embrava::encode(c); });
}

void delcom_command(Input in) {
  round_trip(in, fw::delcom::decode_command, [](const fw::delcom::Command& c) { return fw::delcom::encode(c); });
}
void delcom_firmware_info(Input in) {
  round_trip(in, fw::delcom::decode_firmware_info, fw::delcom::encode_firmware_info);
}

// Bytes 0-5: bmRequestType, bRequest, wValue (BE), wIndex (BE); the rest is the data stage.
void udmx_request(Input in) {
  if (in.size() < 6) return;
  const ControlSetup setup{in[0], in[1], static_cast<std::uint16_t>((in[2] << 8) | in[3]),
                           static_cast<std::uint16_t>((in[4] << 8) | in[5])};
  auto range = fw::udmx::decode(setup, in.subspan(6));
  if (!range.ok()) return;
  auto req = fw::udmx::encode(*range);
  require(req.ok());
  auto again = fw::udmx::decode(req->setup, req->data);
  require(again.ok() && *again == *range);
}

void dmx_fixture_slots(Input in) {
  static const fw::dmx::FixtureProfile profile{
      "fuzz", 11, 16, {{fw::dmx::Role::dimmer, 0}, {fw::dmx::Role::r, 2}, {fw::dmx::Role::g, 4}, {fw::dmx::Role::b, 6}, {fw::dmx::Role::w, 8}},
      {{10, 255}}};
  auto state = fw::dmx::decode(profile, in);
  if (!state.ok()) return;
  const Bytes slots = fw::dmx::render(profile, state->colour, state->dimmer);
  auto again = fw::dmx::decode(profile, slots);
  require(again.ok() && *again == *state);
}
void edutainer_lamp_set_levels(Input in) {
  round_trip(in, fw::edutainer_lamp::decode_set_levels,
             [](const fw::edutainer_lamp::SetLevels& s) { return fw::edutainer_lamp::encode(s); });
}
void edutainer_lamp_watchdog(Input in) {
  round_trip(in, fw::edutainer_lamp::decode_watchdog,
             [](const fw::edutainer_lamp::Watchdog& w) { return fw::edutainer_lamp::encode(w); });
}
void edutainer_lamp_status(Input in) {
  auto s = fw::edutainer_lamp::decode_status(in);
  if (!s.ok()) return;
  const auto bytes = fw::edutainer_lamp::encode(*s);
  auto again = fw::edutainer_lamp::decode_status(bytes);
  require(again.ok() && *again == *s);
}
void edutainer_lamp_modbus_set_levels(Input in) {
  const auto regs = as_registers(in);
  auto s = fw::edutainer_lamp::modbus_decode_set_levels(regs);
  if (!s.ok()) return;
  auto again = fw::edutainer_lamp::modbus_decode_set_levels(fw::edutainer_lamp::modbus_encode(*s).values);
  require(again.ok() && *again == *s);
}
void edutainer_lamp_modbus_watchdog(Input in) {
  const auto regs = as_registers(in);
  auto w = fw::edutainer_lamp::modbus_decode_watchdog(regs);
  if (!w.ok()) return;
  auto again = fw::edutainer_lamp::modbus_decode_watchdog(fw::edutainer_lamp::modbus_encode(*w).values);
  require(again.ok() && *again == *w);
}
void edutainer_lamp_modbus_status(Input in) {
  const auto regs = as_registers(in);
  (void)fw::edutainer_lamp::modbus_check_signature(regs);
  auto s = fw::edutainer_lamp::modbus_decode_status(regs);
  if (!s.ok()) return;
  auto again = fw::edutainer_lamp::modbus_decode_status(fw::edutainer_lamp::modbus_encode_status(*s));
  require(again.ok() && *again == *s);
}

void modbus_decode_colour(Input in) {
  static const fw::modbus::ModbusMap map = [] {
    fw::modbus::ModbusMap m;
    m.name = "fuzz";
    m.scale = 1000;
    m.channels = {{fw::modbus::Channel::g, 0}, {fw::modbus::Channel::r, 1}, {fw::modbus::Channel::b, 2}, {fw::modbus::Channel::w, 3}};
    return m;
  }();
  if (in.empty()) return;
  (void)fw::modbus::decode_colour(map, in[0] % 4, as_registers(in.subspan(1)));
}

}  // namespace ae::fuzz
