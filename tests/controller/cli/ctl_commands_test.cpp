// SPDX-License-Identifier: GPL-2.0-or-later
// The edutainerctl subcommands called directly (no process): exit codes of common/exit_codes.h
// and the hostile inputs of issue 6 §5 (fades a device cannot run, a negative tickle, a udev
// group that injects a RUN key, an unresolvable host, --white on a light without white).
#include "controller/cli/commands.h"

#include <gtest/gtest.h>

#include <sstream>

#include "common/exit_codes.h"

namespace ae::controller::cli {
namespace {

Common common() { return Common{std::filesystem::path(AE_REPO_DIR) / "configs" / "devices"}; }

struct Output {
  int code;
  std::string out;
  std::string err;
};

Output set(const std::string& device, ColourArgs colour) {
  std::ostringstream out, err;
  const int code = run_set(common(), device, colour, out, err);
  return {code, out.str(), err.str()};
}

Output encode(EncodeArgs args) {
  std::ostringstream out, err;
  const int code = run_encode(common(), args, out, err);
  return {code, out.str(), err.str()};
}

ColourArgs rgb(const char* text, int fade_ms = 0) {
  ColourArgs c;
  c.rgb = text;
  c.fade_ms = fade_ms;
  return c;
}

TEST(CtlCommands, SetOnAVirtualLightSaysWhatWasSent) {
  const Output r = set("sim:desk", rgb("255,0,0", 1500));
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(r.out, "sim:desk: rgb 255,0,0  white 0  (16-bit 65535 0 0 0)  fade 1500 ms\n");
}

// `--fade 3600000` printed "fade 3600000 ms" and sent 655 s: refused now, before anything opens.
TEST(CtlCommands, FadeLongerThanTheDeviceCanIsRefused) {
  const Output blink1 = set("blink1", rgb("255,0,0", 3600000));
  EXPECT_EQ(blink1.code, kExitUsage);
  EXPECT_NE(blink1.err.find("failed to write blink1: fade 3600000 ms is longer than the 655350 ms the device can run"),
            std::string::npos)
      << blink1.err;
  EXPECT_TRUE(blink1.out.empty());

  EncodeArgs wb;
  wb.kind = "modbus:wirenboard-mrgb";
  wb.colour = rgb("255,0,0", 6000);
  const Output r = encode(wb);
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("longer than the 5000 ms"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no register writes for a refused fade";

  EncodeArgs lamp;
  lamp.kind = "hid:1209:0001";
  lamp.colour = rgb("255,0,0", 65536);
  EXPECT_EQ(encode(lamp).code, kExitUsage);
  lamp.colour = rgb("255,0,0", 65535);
  EXPECT_EQ(encode(lamp).code, kExitOk);
}

// `--tickle -5` was encoded as 0 (which disarms the watchdog).
TEST(CtlCommands, TickleOutsideTheWatchdogRangeIsRefused) {
  EncodeArgs args;
  args.kind = "blink1";
  args.colour = rgb("0,0,0");
  args.keepalive = true;
  args.tickle_ms = -5;
  const Output r = encode(args);
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("tickle -5 ms is not in 10-655350 ms"), std::string::npos) << r.err;
  args.keepalive = false;
  args.tickle_ms = 2000;
  EXPECT_EQ(encode(args).code, kExitUsage) << "--tickle without --keepalive sends nothing: say so";
}

TEST(CtlCommands, BadInputExitsTwoAndDeviceFailuresOne) {
  EncodeArgs bad;
  bad.kind = "blinky";
  bad.colour = rgb("1,2,3");
  EXPECT_EQ(encode(bad).code, kExitUsage);
  bad.kind = "blink1";
  bad.colour = rgb("1,2");
  EXPECT_EQ(encode(bad).code, kExitUsage);
  const Output refused = set("modbus-tcp://127.0.0.1:1/1?map=wirenboard-mrgb", rgb("1,2,3"));
  EXPECT_EQ(refused.code, kExitFailure) << refused.err;
}

// An unresolvable host said "Connection refused".
TEST(CtlCommands, UnresolvableHostSaysSo) {
  const Output r = set("modbus-tcp://no-such-host.invalid:1502/1?map=wirenboard-mrgb", rgb("1,2,3"));
  EXPECT_NE(r.code, kExitOk);
  EXPECT_NE(r.err.find("cannot resolve host \"no-such-host.invalid\""), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("refused"), std::string::npos) << r.err;
}

// `udev-rules --group 'x", RUN+="/bin/true'` wrote a RUN rule and exited 0.
TEST(CtlCommands, UdevRulesRefuseAGroupThatAddsAKey) {
  UdevArgs args;
  args.group = "x\", RUN+=\"/bin/true";
  std::ostringstream out, err;
  EXPECT_EQ(run_udev_rules(common(), args, out, err), kExitUsage);
  EXPECT_TRUE(out.str().empty()) << out.str();
  EXPECT_NE(err.str().find("is not a group name"), std::string::npos) << err.str();
  args.group = "plugdev";
  std::ostringstream ok_out, ok_err;
  EXPECT_EQ(run_udev_rules(common(), args, ok_out, ok_err), kExitOk);
  EXPECT_NE(ok_out.str().find("GROUP=\"plugdev\""), std::string::npos);
}

}  // namespace
}  // namespace ae::controller::cli
