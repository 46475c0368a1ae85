// SPDX-License-Identifier: GPL-2.0-or-later
// `edutainerctl encode` prints the bytes of the devices.md vectors; errors exit non-zero and
// name the device. Runs the built binary.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace {

struct CliRun {
  int code;
  std::string out;
};

std::string edutainerctl() { return ae::test::executable("edutainerctl").string(); }

CliRun run(const std::string& args) {
  const auto r = ae::test::run_command(edutainerctl() + " " + args);
  return {r.exit_code, r.output};
}

TEST(CtlCli, EncodeBlink1) {
  // devices.md §3.1: set now `01 6E R G B 00 00 00` + spare; fade `01 63 R G B Th Tl n`, 500 ms = 50 = 0x0032
  EXPECT_EQ(run("encode blink1 --rgb 255,0,0").out, "feature 01 6e ff 00 00 00 00 00 00\n");
  EXPECT_EQ(run("encode blink1 --rgb 255,255,255 --fade 5000").out, "feature 01 63 ff ff ff 01 f4 00 00\n");
  EXPECT_EQ(run("encode blink1 --rgb 0,0,0 --version").out,
            "feature 01 6e 00 00 00 00 00 00 00\nfeature 01 76 00 00 00 00 00 00 00\n");
}

TEST(CtlCli, EncodeBlinkStickLuxaforBlynclight) {
  EXPECT_EQ(run("encode blinkstick --rgb 1,2,3").out, "feature 01 01 02 03\n");             // §3.2 `01 R G B`
  EXPECT_EQ(run("encode luxafor --rgb 1,2,3").out, "output 00 01 ff 01 02 03 00 00 00\n");  // §3.3 static
  EXPECT_EQ(run("encode blynclight --rgb 1,2,3").out, "output 00 01 03 02 00 00 00 ff 22\n");  // §3.5 R B G
}

TEST(CtlCli, EncodeKuandoWithKeepAlive) {
  const CliRun r = run("encode kuando --rgb 255,0,0 --keepalive");
  EXPECT_EQ(r.code, 0);
  // §3.4: jump step `10 00 64 00 00 00 00 80` (R = 100 %, update flag), keep-alive step `8f ...`
  EXPECT_EQ(r.out.rfind("output 00 10 00 64 00 00 00 00 80 ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\noutput 00 8f 00 00 00 00 00 00 00 "), std::string::npos) << r.out;
}

TEST(CtlCli, EncodeModbusMapPrintsRegisterWrites) {
  const CliRun r = run("encode modbus:wirenboard-mrgb --rgb 255,0,0 --fade 1000");
  EXPECT_EQ(r.code, 0) << r.out;
  // §6.1 WB-MRGB: 13 = fade x 10 ms; 0 G, 1 R, 2 B, 3 W
  EXPECT_EQ(r.out, "fc16 write 13 = 100\nfc16 write 0 = 0 255 0 0\n");
}

TEST(CtlCli, EncodeUdmxAndLamp) {
  EXPECT_EQ(run("encode udmx/1 --rgb 10,20,30").out, "control_out 40 02 0003 0000 0a 14 1e\n");
  const CliRun lamp = run("encode hid:1209:0001 --rgb 255,0,0 --fade 100");
  EXPECT_EQ(lamp.code, 0);
  EXPECT_EQ(lamp.out.rfind("feature 01 ", 0), 0u) << lamp.out;
}

TEST(CtlCli, ErrorsExitNonZeroAndNameTheDevice) {
  const CliRun bad = run("encode blinky --rgb 1,2,3");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("failed to set up blinky: unknown device family \"blinky\""), std::string::npos) << bad.out;
  const CliRun malformed = run("encode bl/inky --rgb 1,2,3");
  EXPECT_EQ(malformed.code, 2);
  EXPECT_NE(malformed.out.find("failed to parse device address \"bl/inky\""), std::string::npos) << malformed.out;
  const CliRun rgb = run("encode blink1 --rgb 1,2");
  EXPECT_NE(rgb.code, 0);
  EXPECT_NE(rgb.out.find("expected three values"), std::string::npos);
  const CliRun refused = run("set modbus-tcp://127.0.0.1:1/1?map=wirenboard-mrgb --rgb 1,2,3");
  EXPECT_EQ(refused.code, 1);
  EXPECT_NE(refused.out.find("failed to connect to modbus-tcp://127.0.0.1:1/1"), std::string::npos) << refused.out;
  EXPECT_EQ(run("set sim:desk --rgb 1,2,3").code, 0);
}

// CLI11's own codes (104-106) leaked out for argument errors: they are usage errors, exit 2.
TEST(CtlCli, ArgumentErrorsExitTwo) {
  EXPECT_EQ(run("set").code, 2);
  EXPECT_EQ(run("set sim:x --rgb 1,2,3 --fade abc").code, 2);
  EXPECT_EQ(run("set sim:x --rgb 1,2,3 --bogus").code, 2);
  EXPECT_EQ(run("no-such-command").code, 2);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("--help").code, 0);
}

TEST(CtlCli, HelpListsTheAcceptedValuesOnce) {
  const CliRun r = run("set --help");
  // The address forms come from address_forms(), with the families of the catalogue.
  const std::string families = "blink1, blinkstick, luxafor, kuando, blynclight, delcom, edutainer_lamp";
  EXPECT_NE(r.out.find("FAMILY[:SERIAL] (" + families + ")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("added into R, G and B"), std::string::npos) << r.out;
  // An unknown family is a usage error listing the same families.
  const CliRun bad = run("encode blinky --rgb 1,2,3");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("unknown device family \"blinky\""), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find(" lists " + families + ")"), std::string::npos) << bad.out;
  // A malformed one is refused by the parser, with the forms.
  const CliRun malformed = run("encode Blinky --rgb 1,2,3");
  EXPECT_EQ(malformed.code, 2);
  EXPECT_NE(malformed.out.find("FAMILY[:SERIAL], hid:VID:PID[:SERIAL]"), std::string::npos) << malformed.out;
}

TEST(CtlCli, HelpOnEachCommand) {
  for (const char* c : {"devices", "set", "get", "encode", "udev-rules"}) {
    const CliRun r = run(std::string(c) + " --help");
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

// The daemon commands' flags and the "no daemon" message, through the built binary (the
// exchanges themselves: tests/daemon/api/ctl_daemon_commands_test.cpp).
TEST(CtlCli, DaemonCommandsWithoutADaemon) {
  const std::string url = "http://127.0.0.1:" + std::to_string(ae::test::free_tcp_port());
  const CliRun status = run("status --api " + url);
  EXPECT_EQ(status.code, 1) << status.out;
  EXPECT_NE(status.out.find(url), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("is it running"), std::string::npos) << status.out;
  EXPECT_EQ(run("reveal knee --light red --rgb 1,2,3 --api " + url).code, 2);  // one of them only
  EXPECT_EQ(run("reveal knee --api " + url).code, 2);                          // none given
  EXPECT_EQ(run("reveal knee --light red --hold-ms -5 --api " + url).code, 2);
  EXPECT_EQ(run("reveal knee --light red --hold-ms NaN --api " + url).code, 2);
  EXPECT_EQ(run("cycle").code, 2);  // no station
  EXPECT_EQ(run("blackout --api ftp://x").code, 2);
}

}  // namespace
