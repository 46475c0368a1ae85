// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include "controller/devices/address.h"

#include <string>
#include <vector>

namespace ae::controller {
namespace {

DeviceAddress must(std::string_view text) {
  auto a = parse_address(text);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message());
  return a.ok() ? *a : DeviceAddress{};
}

std::string error_of(std::string_view text) {
  auto a = parse_address(text);
  EXPECT_FALSE(a.ok()) << text << " parsed";
  return a.ok() ? "" : a.error().message();
}

TEST(CtlAddress, HidFamiliesWithAndWithoutSerial) {
  const auto a = must("blink1:2000ab12");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::hid_family);
  EXPECT_EQ(a.family, "blink1");
  EXPECT_EQ(a.serial, "2000ab12");
  EXPECT_EQ(display_name(a), "blink1 2000ab12");
  for (const char* f : {"blinkstick", "luxafor", "kuando", "blynclight", "delcom"}) {
    const auto b = must(f);
    EXPECT_EQ(b.family, f);
    EXPECT_FALSE(b.serial.has_value());
  }
  EXPECT_EQ(must("blinkstick:BS000123-3.0").serial, "BS000123-3.0");
}

TEST(CtlAddress, HidLamp) {
  const auto a = must("hid:1209:0001:AE0042");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::hid_lamp);
  EXPECT_EQ(a.usb_id, (UsbId{0x1209, 0x0001}));
  EXPECT_EQ(a.serial, "AE0042");
  EXPECT_EQ(display_name(a), "hid 1209:0001 AE0042");
  EXPECT_FALSE(must("hid:0x1209:1").serial.has_value());
  EXPECT_NE(error_of("hid:1209").find("hid:VID:PID"), std::string::npos);
  EXPECT_NE(error_of("hid:12g9:0001").find("hex"), std::string::npos);
  EXPECT_NE(error_of("hid:12345:0001").find("hex"), std::string::npos);
}

TEST(CtlAddress, Udmx) {
  const auto a = must("udmx/1");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::udmx);
  EXPECT_EQ(a.channel, 1);
  const auto b = must("udmx:0042/510");
  EXPECT_EQ(b.serial, "0042");
  EXPECT_EQ(display_name(b), "udmx 0042/510");
  EXPECT_NE(error_of("udmx").find("missing /CHANNEL"), std::string::npos);
  EXPECT_NE(error_of("udmx/0").find("1-510"), std::string::npos);
  EXPECT_NE(error_of("udmx/511").find("1-510"), std::string::npos);
  EXPECT_NE(error_of("udmx:/3").find("bad serial"), std::string::npos);
}

TEST(CtlAddress, ModbusTcp) {
  const auto a = must("modbus-tcp://127.0.0.1:1502/1?map=wirenboard-mrgb");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::modbus_tcp);
  EXPECT_EQ(a.modbus.host, "127.0.0.1");
  EXPECT_EQ(a.modbus.port, 1502);
  EXPECT_EQ(a.modbus.unit, 1);
  EXPECT_EQ(a.map, "wirenboard-mrgb");
  EXPECT_EQ(display_name(a), "modbus-tcp://127.0.0.1:1502/1");
  const auto v6 = must("modbus-tcp://[::1]:502/7?map=x&timeout=250");
  EXPECT_EQ(v6.modbus.host, "::1");
  EXPECT_EQ(v6.modbus.response_timeout, std::chrono::milliseconds(250));
  EXPECT_EQ(display_name(v6), "modbus-tcp://[::1]:502/7");
  EXPECT_NE(error_of("modbus-tcp://127.0.0.1:1502/1").find("missing ?map=NAME"), std::string::npos);
  EXPECT_NE(error_of("modbus-tcp://127.0.0.1/1?map=x").find("missing :PORT"), std::string::npos);
  EXPECT_NE(error_of("modbus-tcp://127.0.0.1:70000/1?map=x").find("1-65535"), std::string::npos);
  EXPECT_NE(error_of("modbus-tcp://127.0.0.1:502?map=x").find("missing /UNIT"), std::string::npos);
  EXPECT_NE(error_of("modbus-tcp://h:502/1?map=x&speed=3").find("unknown option speed"), std::string::npos);
  EXPECT_NE(error_of("modbus-tcp://h:502/1?map=x&map=y").find("given twice"), std::string::npos);
  EXPECT_NE(error_of("modbus-tcp://h:502/1?map=../etc").find("map name"), std::string::npos);
}

TEST(CtlAddress, ModbusRtu) {
  const auto a = must("modbus-rtu:///dev/ttyUSB0?baud=19200&parity=E&unit=3&map=ledsc-rgbw");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::modbus_rtu);
  EXPECT_EQ(a.modbus.device, "/dev/ttyUSB0");
  EXPECT_EQ(a.modbus.baud, 19200);
  EXPECT_EQ(a.modbus.parity, 'E');
  EXPECT_EQ(a.modbus.unit, 3);
  EXPECT_EQ(display_name(a), "modbus-rtu:///dev/ttyUSB0/3");
  const auto d = must("modbus-rtu:///tmp/x/ttyV0?map=m&stop=2&data=7");
  EXPECT_EQ(d.modbus.parity, 'N');
  EXPECT_EQ(d.modbus.unit, 1);
  EXPECT_EQ(d.modbus.stop_bits, 2);
  EXPECT_EQ(d.modbus.data_bits, 7);
  EXPECT_NE(error_of("modbus-rtu://dev/ttyUSB0?map=m").find("absolute path"), std::string::npos);
  EXPECT_NE(error_of("modbus-rtu:///dev/ttyUSB0?map=m&parity=X").find("N, E or O"), std::string::npos);
  EXPECT_NE(error_of("modbus-rtu:///dev/ttyUSB0?map=m&unit=0").find("1-247"), std::string::npos);
  EXPECT_NE(error_of("modbus-rtu:///dev/ttyUSB0?map=m&baud=fast").find("baud"), std::string::npos);
}

TEST(CtlAddress, Sim) {
  const auto a = must("sim:desk-lamp");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::sim);
  EXPECT_EQ(a.sim_name, "desk-lamp");
  EXPECT_NE(error_of("sim:").find("sim:NAME"), std::string::npos);
}

TEST(CtlAddress, Ola) {
  const auto a = must("ola:1/4");
  EXPECT_EQ(a.kind, DeviceAddress::Kind::ola);
  EXPECT_EQ(a.universe, 1u);
  EXPECT_EQ(a.channel, 4);
  EXPECT_EQ(a.ola_port, 9010);
  EXPECT_EQ(display_name(a), "ola:1/4");
  const auto b = must("ola:4294967295/510?port=9011");
  EXPECT_EQ(b.universe, 4294967295u);
  EXPECT_EQ(b.channel, 510);
  EXPECT_EQ(b.ola_port, 9011);
  EXPECT_EQ(display_name(b), "ola:4294967295/510?port=9011");
  EXPECT_EQ(must("ola:0/1").universe, 0u);
  for (const auto& [text, reason] :
       std::vector<std::pair<std::string, std::string>>{{"ola:", "missing /CHANNEL"},
                                                        {"ola:1", "missing /CHANNEL"},
                                                        {"ola:/1", "universe \"\""},
                                                        {"ola:-1/1", "universe \"-1\""},
                                                        {"ola:4294967296/1", "universe \"4294967296\""},
                                                        {"ola:one/1", "universe \"one\""},
                                                        {"ola:1/0", "must be 1-510"},
                                                        {"ola:1/511", "must be 1-510"},
                                                        {"ola:1/-3", "must be 1-510"},
                                                        {"ola:1/", "must be 1-510"},
                                                        {"ola:1/1.5", "must be 1-510"},
                                                        {"ola:1/1?port=0", "port=0 must be 1-65535"},
                                                        {"ola:1/1?port=65536", "must be 1-65535"},
                                                        {"ola:1/1?port=", "must be 1-65535"},
                                                        {"ola:1/1?port=9010&port=9011", "given twice"},
                                                        {"ola:1/1?host=10.0.0.1", "unknown option host"},
                                                        {"ola:1/1?port", "not KEY=VALUE"}}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(reason), std::string::npos) << text << ": " << e;
    EXPECT_NE(e.find("failed to parse device address \"" + text + "\""), std::string::npos) << e;
  }
  EXPECT_NE(address_forms().find("ola:UNIVERSE/CHANNEL[?port=RPC_PORT]"), std::string::npos) << address_forms();
}

TEST(CtlAddress, ErrorsNameTheAddressAndTheForms) {
  const std::string e = error_of("Blinky:12");
  EXPECT_EQ(e.rfind("failed to parse device address \"Blinky:12\": unknown device kind \"Blinky\"", 0), 0u) << e;
  EXPECT_NE(e.find("modbus-tcp://HOST:PORT/UNIT?map=NAME"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("blink1:").find("bad serial"), std::string::npos);
  EXPECT_NE(error_of("modbus://x").find("modbus-tcp://"), std::string::npos);
  EXPECT_EQ(must("  kuando:ABC \n").serial, "ABC");
}

// Parsing is pure: any well-formed family is an address; the catalogue says which exist
// (CtlDrivers.FamiliesComeFromTheCatalogue).
TEST(CtlAddress, AnyWellFormedFamilyParses) {
  for (const char* f : {"blinky", "new_light2", "edutainer_lamp"}) {
    const auto a = must(f);
    EXPECT_EQ(a.kind, DeviceAddress::Kind::hid_family);
    EXPECT_EQ(a.family, f);
  }
  for (const char* bad : {"Blinky", "2light", "_x", "bl-ink", "bl.ink:12"}) {
    auto r = parse_address(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind(), ErrorKind::invalid_input);
    EXPECT_NE(r.error().message().find(address_forms()), std::string::npos) << r.error().message();
  }
  const std::vector<std::string> families{"blink1", "blynclight"};
  EXPECT_EQ(address_forms(families).rfind("FAMILY[:SERIAL] (blink1, blynclight), hid:VID:PID[:SERIAL]", 0), 0u)
      << address_forms(families);
  EXPECT_EQ(address_forms().rfind("FAMILY[:SERIAL], hid:VID:PID[:SERIAL]", 0), 0u) << address_forms();
}

}  // namespace
}  // namespace ae::controller
