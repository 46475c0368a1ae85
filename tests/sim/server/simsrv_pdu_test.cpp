// SPDX-License-Identifier: GPL-2.0-or-later
// The Modbus request rules of the slave, without sockets (Modbus Application Protocol 1.1b3 and
// Modbus Messaging on TCP/IP 1.0b): replies and exception PDUs per function code, function codes
// of 0x80 and above are exceptions and never look like a normal reply, and the MBAP header is
// checked (protocol id 0, length = unit id + PDU, 2..254).
#include <gtest/gtest.h>

#include <vector>

#include "sim/devices/edutainer_lamp_emulator.h"
#include "sim/devices/modbus_dimmer_emulator.h"
#include "sim/server/modbus_pdu.h"
#include "sim/server/modbus_sim.h"

namespace ae::sim {
namespace {

struct Rig {
  FakeClock clock;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, {}};
};

TEST(SimsrvPdu, ReadHoldingAndWriteMultiple) {
  Rig rig;
  const Bytes write{0x10, 0x00, 0x00, 0x00, 0x03, 0x06, 0x00, 0x0A, 0x00, 0x14, 0x00, 0x1E};
  EXPECT_EQ(answer_pdu(rig.dev, write), (Bytes{0x10, 0x00, 0x00, 0x00, 0x03}));
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x03, 0x00, 0x00, 0x00, 0x03}),
            (Bytes{0x03, 0x06, 0x00, 0x0A, 0x00, 0x14, 0x00, 0x1E}));
  const Bytes single{0x06, 0x00, 0x01, 0x00, 0x63};
  EXPECT_EQ(answer_pdu(rig.dev, single), single);  // the echo
  EXPECT_EQ(rig.dev.holding(1), 0x63);
}

TEST(SimsrvPdu, RefusalsAreExceptionPdus) {
  Rig rig;
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x03, 0x00, 0x32, 0x00, 0x01}), (Bytes{0x83, 0x02}));              // unmapped
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x03, 0x00, 0x00, 0x00, 0x00}), (Bytes{0x83, 0x03}));              // count 0
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x03, 0x00, 0x00, 0x00, 0x7E}), (Bytes{0x83, 0x03}));              // count 126
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x03, 0x00, 0x00}), (Bytes{0x83, 0x03}));                          // short
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x10, 0x00, 0x00, 0x00, 0x02, 0x04, 0x00}), (Bytes{0x90, 0x03}));  // byte count
  EXPECT_EQ(answer_pdu(rig.dev, Bytes{0x2B, 0x0E, 0x01, 0x00}), (Bytes{0xAB, 0x01}));                    // not served
  EXPECT_TRUE(answer_pdu(rig.dev, Bytes{}).empty());
}

TEST(SimsrvPdu, BitReadsPackEightToAByteLowestFirst) {
  FakeClock clock;
  ModbusDimmerOptions options;
  options.buttons = 10;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, options};
  for (std::uint16_t i : {0, 2, 9}) ASSERT_EQ(dev.set_discrete_input(i, true), ModbusException::none);
  EXPECT_EQ(answer_pdu(dev, Bytes{0x02, 0x00, 0x00, 0x00, 0x0A}), (Bytes{0x02, 0x02, 0x05, 0x02}));
  EXPECT_EQ(answer_pdu(dev, Bytes{0x02, 0x00, 0x09, 0x00, 0x01}), (Bytes{0x02, 0x01, 0x01}));
  EXPECT_EQ(answer_pdu(dev, Bytes{0x01, 0x00, 0x00, 0x00, 0x08}), (Bytes{0x01, 0x01, 0x00}));  // coils: released
  EXPECT_EQ(answer_pdu(dev, Bytes{0x02, 0x00, 0x00, 0x00, 0x0B}), (Bytes{0x82, 0x02}));        // past the last input
  EXPECT_EQ(answer_pdu(dev, Bytes{0x02, 0xFF, 0xFF, 0x00, 0x02}), (Bytes{0x82, 0x02}));        // wraps past 65535
  EXPECT_EQ(answer_pdu(dev, Bytes{0x02, 0x00, 0x00, 0x00, 0x00}), (Bytes{0x82, 0x03}));        // count 0
  EXPECT_EQ(answer_pdu(dev, Bytes{0x01, 0x00, 0x00, 0x07, 0xD1}), (Bytes{0x81, 0x03}));        // count 2001
  EXPECT_EQ(answer_pdu(dev, Bytes{0x01, 0x00, 0x00, 0x00}), (Bytes{0x81, 0x03}));              // short
}

TEST(SimsrvPdu, CoilWritesFc05AndFc15) {
  FakeClock clock;
  ModbusDimmerOptions options;
  options.buttons = 10;
  ModbusDimmerEmulator dev{wirenboard_mrgbw_map(), clock, options};
  const Bytes on{0x05, 0x00, 0x03, 0xFF, 0x00};
  EXPECT_EQ(answer_pdu(dev, on), on);  // the echo
  EXPECT_EQ(answer_pdu(dev, Bytes{0x01, 0x00, 0x00, 0x00, 0x0A}), (Bytes{0x01, 0x02, 0x08, 0x00}));
  EXPECT_EQ(answer_pdu(dev, Bytes{0x05, 0x00, 0x03, 0x00, 0x01}), (Bytes{0x85, 0x03}));  // neither FF00 nor 0000
  EXPECT_EQ(answer_pdu(dev, Bytes{0x05, 0x00, 0x0A, 0xFF, 0x00}), (Bytes{0x85, 0x02}));  // no coil 10
  // FC15: coils 0..9 = 1,0,0,0,0,0,0,1 | 1,1
  EXPECT_EQ(answer_pdu(dev, Bytes{0x0F, 0x00, 0x00, 0x00, 0x0A, 0x02, 0x81, 0x03}),
            (Bytes{0x0F, 0x00, 0x00, 0x00, 0x0A}));
  EXPECT_EQ(answer_pdu(dev, Bytes{0x01, 0x00, 0x00, 0x00, 0x0A}), (Bytes{0x01, 0x02, 0x81, 0x03}));
  EXPECT_EQ(answer_pdu(dev, Bytes{0x0F, 0x00, 0x00, 0x00, 0x0A, 0x01, 0x81}), (Bytes{0x8F, 0x03}));  // byte count
  EXPECT_EQ(answer_pdu(dev, Bytes{0x0F, 0x00, 0x05, 0x00, 0x06, 0x01, 0x3F}), (Bytes{0x8F, 0x02}));  // 5..10
  EXPECT_EQ(answer_pdu(dev, Bytes{0x01, 0x00, 0x00, 0x00, 0x0A}), (Bytes{0x01, 0x02, 0x81, 0x03}));  // unchanged
  // Discrete inputs are read-only to masters: FC05 writes coils only.
  EXPECT_EQ(answer_pdu(dev, Bytes{0x02, 0x00, 0x03, 0x00, 0x01}), (Bytes{0x02, 0x01, 0x00}));
}

TEST(SimsrvPdu, AUnitWithoutBitsAnswersException2) {
  FakeClock clock;
  EdutainerLampModbusEmulator lamp{clock};
  EXPECT_EQ(answer_pdu(lamp, Bytes{0x02, 0x00, 0x00, 0x00, 0x01}), (Bytes{0x82, 0x02}));
  EXPECT_EQ(answer_pdu(lamp, Bytes{0x01, 0x00, 0x00, 0x00, 0x01}), (Bytes{0x81, 0x02}));
  EXPECT_EQ(answer_pdu(lamp, Bytes{0x05, 0x00, 0x00, 0xFF, 0x00}), (Bytes{0x85, 0x02}));
}

TEST(SimsrvPdu, FunctionCodesFrom0x80AreIllegalFunctionNeverANormalReply) {
  Rig rig;
  // libmodbus' reply_exception adds 0x80 in a byte: 0x83 came back as 0x03, a "normal" read reply.
  for (unsigned fc : {0x80u, 0x83u, 0x86u, 0x90u, 0xFFu}) {
    const Bytes reply = answer_pdu(rig.dev, Bytes{static_cast<std::uint8_t>(fc), 0x00, 0x00, 0x00, 0x01});
    ASSERT_EQ(reply.size(), 2u) << fc;
    EXPECT_EQ(reply[0], static_cast<std::uint8_t>(fc | 0x80)) << fc;
    EXPECT_TRUE(is_exception(reply)) << fc;
    EXPECT_EQ(reply[1], 0x01) << fc;
  }
  EXPECT_EQ(rig.dev.holding(0), 0);  // nothing written
}

TEST(SimsrvPdu, MbapFramesAreSplitByTheirLength) {
  const Bytes one{0x12, 0x34, 0x00, 0x00, 0x00, 0x06, 0x01, 0x03, 0x00, 0x00, 0x00, 0x03};
  Bytes stream = one;
  stream.push_back(0x00);  // the next frame's first byte
  const MbapSplit s = split_mbap(stream);
  EXPECT_EQ(s.status, MbapStatus::frame);
  EXPECT_EQ(s.size, one.size());
  EXPECT_EQ(s.header.transaction, 0x1234);
  EXPECT_EQ(s.header.unit, 1);
  for (std::size_t n = 0; n < one.size(); ++n)
    EXPECT_EQ(split_mbap(std::span<const std::uint8_t>(one.data(), n)).status, MbapStatus::need_more) << n;
  const Bytes reply = mbap_frame(s.header, Bytes{0x03, 0x02, 0x00, 0x07});
  EXPECT_EQ(reply, (Bytes{0x12, 0x34, 0x00, 0x00, 0x00, 0x05, 0x01, 0x03, 0x02, 0x00, 0x07}));
}

TEST(SimsrvPdu, MbapProtocolIdAndLengthAreChecked) {
  // Protocol id 1: not Modbus, a whole frame to drop without a reply.
  const Bytes other{0x00, 0x01, 0x00, 0x01, 0x00, 0x06, 0x01, 0x03, 0x00, 0x00, 0x00, 0x03};
  EXPECT_EQ(split_mbap(other).status, MbapStatus::discard);
  EXPECT_EQ(split_mbap(other).size, other.size());
  // Length 0, 1 (no function code) and 255+ cannot be a Modbus frame: the stream is lost.
  for (unsigned length : {0u, 1u, 255u, 0xFFFFu}) {
    const Bytes bad{0x00, 0x01, 0x00, 0x00, static_cast<std::uint8_t>(length >> 8), static_cast<std::uint8_t>(length),
                    0x01, 0x03};
    EXPECT_EQ(split_mbap(bad).status, MbapStatus::bad_length) << length;
  }
}

TEST(SimsrvSim, LampMapGetsTheLampEmulator) {
  fw::modbus::ModbusMap m;
  m.name = "lamp";
  m.driver = "modbus_rgb";
  m.signature = fw::modbus::Signature{100, "AELAMP", 2};
  FakeClock clock;
  auto dev = make_modbus_emulator(m, clock, {});
  EXPECT_NE(dynamic_cast<EdutainerLampModbusEmulator*>(dev.get()), nullptr);
  auto generic = make_modbus_emulator(wirenboard_mrgbw_map(), clock, {});
  EXPECT_NE(dynamic_cast<ModbusDimmerEmulator*>(generic.get()), nullptr);
}

TEST(SimsrvSim, HostPortParsing) {
  auto hp = parse_host_port("127.0.0.1:1502");
  ASSERT_TRUE(hp.ok());
  EXPECT_EQ(hp->first, "127.0.0.1");
  EXPECT_EQ(hp->second, 1502);
  EXPECT_FALSE(parse_host_port("127.0.0.1").ok());
  EXPECT_FALSE(parse_host_port("127.0.0.1:70000").ok());
  EXPECT_FALSE(parse_host_port(":1502").ok());
  auto v6 = parse_host_port("[::1]:1502");
  ASSERT_TRUE(v6.ok());
  EXPECT_EQ(v6->first, "::1");
  EXPECT_FALSE(parse_host_port("::1:1502").ok());  // ambiguous without brackets
  EXPECT_FALSE(parse_host_port("[::1:1502").ok());
  EXPECT_EQ(parse_host_port("localhost:x").error().kind(), ErrorKind::invalid_input);
}

}  // namespace
}  // namespace ae::sim
