// SPDX-License-Identifier: GPL-2.0-or-later
// Visitor buttons: the address forms (hostile inputs included) and Button::poll over recorded
// links (what it asks the unit, and that a lost link is closed, reopened after a backoff and an
// exception response is not). The in-process emulator test is in tests/sim/links, the one
// against edutainer-sim over TCP in tests/controller/transport/ctl_sim_interop_test.
#include <gtest/gtest.h>

#include <string>

#include "controller/devices/button.h"
#include "controller/devices/recording_links.h"

namespace ae::controller {
namespace {

using namespace std::chrono_literals;

std::string error_of(std::string_view text) {
  auto parsed = parse_button_address(text);
  if (parsed) return "(parsed)";
  EXPECT_EQ(parsed.error().kind(), ErrorKind::invalid_input) << text;
  return parsed.error().message();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CtlButton, TcpDiscreteAndCoil) {
  auto d = parse_button_address(" modbus-tcp://127.0.0.1:1502/1?discrete=3 ");
  ASSERT_TRUE(d.ok()) << d.error().message();
  EXPECT_EQ(d->endpoint.kind, ModbusEndpoint::Kind::tcp);
  EXPECT_EQ(d->endpoint.host, "127.0.0.1");
  EXPECT_EQ(d->endpoint.port, 1502);
  EXPECT_EQ(d->endpoint.unit, 1);
  EXPECT_EQ(d->input, ButtonAddress::Input::discrete);
  EXPECT_EQ(d->index, 3);
  EXPECT_EQ(d->text, "modbus-tcp://127.0.0.1:1502/1?discrete=3");
  EXPECT_EQ(display_name(*d), "modbus-tcp://127.0.0.1:1502/1 discrete 3");

  auto c = parse_button_address("modbus-tcp://[::1]:502/7?coil=65535&timeout=50");
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->input, ButtonAddress::Input::coil);
  EXPECT_EQ(c->index, 65535);
  EXPECT_EQ(c->endpoint.host, "::1");
  EXPECT_EQ(c->endpoint.response_timeout, 50ms);
  EXPECT_EQ(display_name(*c), "modbus-tcp://[::1]:502/7 coil 65535");
}

TEST(CtlButton, RtuForm) {
  auto r = parse_button_address("modbus-rtu:///dev/ttyUSB0?baud=9600&parity=E&unit=3&discrete=0&stop=2");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->endpoint.kind, ModbusEndpoint::Kind::rtu);
  EXPECT_EQ(r->endpoint.device, "/dev/ttyUSB0");
  EXPECT_EQ(r->endpoint.baud, 9600);
  EXPECT_EQ(r->endpoint.parity, 'E');
  EXPECT_EQ(r->endpoint.unit, 3);
  EXPECT_EQ(r->endpoint.stop_bits, 2);
  EXPECT_EQ(r->index, 0);
  EXPECT_EQ(display_name(*r), "modbus-rtu:///dev/ttyUSB0/3 discrete 0");
}

TEST(CtlButton, HostileAddressesAreRefusedWithTheReason) {
  const std::string tcp = "modbus-tcp://127.0.0.1:1502/1";
  EXPECT_TRUE(has(error_of(""), "empty"));
  EXPECT_TRUE(has(error_of(tcp), "missing ?discrete=N or ?coil=N"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete="), "must be a bit address 0-65535"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete=-1"), "discrete=-1 must be a bit address 0-65535"));
  EXPECT_TRUE(has(error_of(tcp + "?coil=65536"), "coil=65536 must be a bit address"));
  EXPECT_TRUE(has(error_of(tcp + "?coil=99999999999999999999"), "must be a bit address"));
  EXPECT_TRUE(has(error_of(tcp + "?coil=0x10"), "must be a bit address"));
  EXPECT_TRUE(has(error_of(tcp + "?coil=1.5"), "must be a bit address"));
  EXPECT_TRUE(has(error_of(tcp + "?coil= 1"), "must be a bit address"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete=1&coil=2"), "not both"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete=1&discrete=2"), "given twice"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete=1&colour=red"), "unknown option colour"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete=1&map=wirenboard-mrgb"), "a button has no register map"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete"), "is not KEY=VALUE"));
  EXPECT_TRUE(has(error_of(tcp + "?discrete=1&timeout=0"), "timeout=0 must be 10-10000"));
  EXPECT_TRUE(has(error_of("modbus-tcp://127.0.0.1:99999/1?discrete=1"), "must be 1-65535"));
  EXPECT_TRUE(has(error_of("modbus-tcp://127.0.0.1:1502/256?discrete=1"), "must be 0-255"));
  EXPECT_TRUE(has(error_of("modbus-tcp://127.0.0.1:1502?discrete=1"), "missing /UNIT"));
  EXPECT_TRUE(has(error_of("modbus-rtu://dev/ttyUSB0?discrete=1"), "absolute path"));
  EXPECT_TRUE(has(error_of("modbus-rtu:///dev/ttyUSB0?unit=0&discrete=1"), "unit=0 must be 1-247"));
  EXPECT_TRUE(has(error_of("blink1:1234"), "modbus addresses start with"));
  EXPECT_TRUE(has(error_of("sim:button"), "modbus addresses start with"));
  // Every error names the address and shows the forms.
  const std::string e = error_of(tcp + "?coil=-5");
  EXPECT_TRUE(has(e, "failed to parse button address \"" + tcp + "?coil=-5\"")) << e;
  EXPECT_TRUE(has(e, button_address_forms())) << e;
}

ButtonAddress address_of(std::string_view text) {
  auto a = parse_button_address(text);
  EXPECT_TRUE(a.ok());
  return a ? *a : ButtonAddress{};
}

TEST(CtlButton, PollReadsOneBitOfTheRightTable) {
  RecordingLinks links;
  FakeClock clock;
  Button discrete{address_of("modbus-tcp://127.0.0.1:1502/1?discrete=4"), links, clock};
  Button coil{address_of("modbus-tcp://127.0.0.1:1502/1?coil=9"), links, clock};
  EXPECT_EQ(discrete.name(), "modbus-tcp://127.0.0.1:1502/1 discrete 4");
  EXPECT_FALSE(discrete.is_open());
  links.queue_bits({true});
  links.queue_bits({false});
  auto pressed = discrete.poll();
  ASSERT_TRUE(pressed.ok()) << pressed.error().message();
  EXPECT_TRUE(*pressed);
  auto released = coil.poll();
  ASSERT_TRUE(released.ok()) << released.error().message();
  EXPECT_FALSE(*released);
  ASSERT_EQ(links.calls().size(), 2u);
  EXPECT_EQ(describe(links.calls()[0]), "fc02 read 4 count 1");
  EXPECT_EQ(describe(links.calls()[1]), "fc01 read 9 count 1");
  EXPECT_TRUE(discrete.is_open());
  EXPECT_EQ(links.opens(), 2);  // one link each, kept open between polls
  links.queue_bits({true});
  ASSERT_TRUE(discrete.poll().ok());
  EXPECT_EQ(links.opens(), 2);
}

TEST(CtlButton, AMalformedReplyClosesTheLinkAndTheNextPollReopens) {
  RecordingLinks links;
  FakeClock clock;
  Button b{address_of("modbus-tcp://127.0.0.1:1502/1?discrete=0"), links, clock};
  links.queue_bits({true, false});  // two bits for one: the stream is out of step
  auto r = b.poll();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::io);
  EXPECT_TRUE(has(r.error().message(), "failed to poll button modbus-tcp://127.0.0.1:1502/1 discrete 0"))
      << r.error().message();
  EXPECT_FALSE(b.is_open());
  links.queue_bits({false});
  auto again = b.poll();
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_FALSE(*again);
  EXPECT_EQ(links.opens(), 2);
}

TEST(CtlButton, AFailedReadThatIsNotALostLinkKeepsIt) {
  RecordingLinks links;
  FakeClock clock;
  Button b{address_of("modbus-tcp://127.0.0.1:1502/1?coil=0"), links, clock};
  auto r = b.poll();  // no reply queued: a plain failure (ErrorKind::failed), not a lost link
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(b.is_open());
}

/// A provider whose opens fail like an unreachable unit.
class UnreachableLinks final : public LinkProvider {
 public:
  Result<Opened<HidLink>> open_hid(const HidTarget&, const std::string&) override { return fail("no hid"); }
  Result<Opened<UsbLink>> open_usb(const UsbTarget&, const std::string&) override { return fail("no usb"); }
  Result<Opened<ModbusLink>> open_modbus(const ModbusEndpoint&, const std::string&) override {
    ++opens;
    return fail(ErrorKind::device_gone, "Connection refused");
  }
  int opens = 0;
};

TEST(CtlButton, ReconnectAttemptsBackOff) {
  UnreachableLinks links;
  FakeClock clock;
  Button b{address_of("modbus-tcp://127.0.0.1:1502/1?discrete=0"), links, clock};
  auto first = b.poll();
  ASSERT_FALSE(first.ok());
  EXPECT_EQ(first.error().kind(), ErrorKind::device_gone);
  EXPECT_TRUE(has(first.error().message(),
                  "failed to open button modbus-tcp://127.0.0.1:1502/1 discrete 0: Connection refused"))
      << first.error().message();
  EXPECT_EQ(links.opens, 1);
  // Polled at 50 Hz meanwhile: no new attempt before the backoff (500 ms +/- 20 %) has passed.
  for (int i = 0; i < 19; ++i) {
    clock.advance(20ms);
    auto r = b.poll();
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(has(r.error().message(), "next attempt in")) << r.error().message();
  }
  EXPECT_EQ(links.opens, 1);
  clock.advance(300ms);  // 680 ms: past the longest first delay
  (void)b.poll();
  EXPECT_EQ(links.opens, 2);
}

}  // namespace
}  // namespace ae::controller
