// SPDX-License-Identifier: GPL-2.0-or-later
// Kuando Busylight vectors from devices.md §3.4: 64-byte output report without id (hidapi: 00 + 64),
// seven 8-byte steps, then sens timeout trigger FF FF FF chkH chkL; checksum = sum of bytes 0-61.
#include "firmware_iface/devices/kuando/kuando_protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/bytes_matcher.h"

namespace ae::fw::kuando {
namespace {

using ae::test::BytesAre;
using ::testing::HasSubstr;

// 65-byte hidapi buffer: id 00, step 0 as given, steps 1-6 zero, footer, checksum.
std::vector<std::uint8_t> buffer_with(std::array<std::uint8_t, 8> step0, std::uint8_t chk_hi, std::uint8_t chk_lo) {
  std::vector<std::uint8_t> b(65, 0x00);             // [0] hidapi: no report id (§3.4)
  for (std::size_t i = 0; i < 8; ++i) b[1 + i] = step0[i];  // step 0 (report bytes 0-7)
  // steps 1-6 unused (report bytes 8-55); sensitivity, timeout, trigger 0 (bytes 56-58)
  b[1 + 59] = b[1 + 60] = b[1 + 61] = 0xFF;          // padding FF FF FF as the doc says (bytes 59-61)
  b[1 + 62] = chk_hi;                                // 16-bit big-endian sum of bytes 0-61 (bytes 62-63)
  b[1 + 63] = chk_lo;
  return b;
}

TEST(KuandoProtocol, SteadyRedAtFullPercent) {
  const auto expected = buffer_with(
      {
          0x10,  // opcode 1 (jump) << 4 | target step 0
          0x00,  // repeat
          0x64,  // R = 100 % (PWM percent, 0-100)
          0x00,  // G
          0x00,  // B
          0x00,  // on time 0 ...
          0x00,  // ... off time 0: steady
          0x80,  // flags: update << 7, ringtone 0, volume 0
      },
      0x03, 0xF1);  // 0x10 + 0x64 + 0x80 + 3 * 0xFF = 1009 = 0x03F1
  EXPECT_THAT(encode(steady_colour({100, 0, 0})), BytesAre(expected));
}

TEST(KuandoProtocol, KeepAliveFifteenSeconds) {
  const auto expected = buffer_with(
      {
          0x8F,  // opcode 8 (keep-alive) << 4 | timeout 15 s
          0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      },
      0x03, 0x8C);  // 0x8F + 3 * 0xFF = 908 = 0x038C
  EXPECT_THAT(encode(keep_alive(15)), BytesAre(expected));
}

TEST(KuandoProtocol, JumpFlagsPackRingtoneAndVolume) {
  Report r;
  Jump j;
  j.target = 3;
  j.repeat = 2;
  j.colour = {10, 20, 30};
  j.on_tenths = 5;
  j.off_tenths = 5;
  j.update = true;
  j.ringtone = 0x0A;
  j.volume = 5;
  r.steps[0] = j;
  r.sensitivity = 1;
  r.timeout = 2;
  r.trigger = 3;
  const Buffer b = encode(r);
  const std::array<std::uint8_t, 8> step0 = {
      0x13,              // jump, target 3
      0x02,              // repeat 2
      0x0A, 0x14, 0x1E,  // R, G, B percent
      0x05, 0x05,        // on, off in 0.1 s
      0xD5,              // update 0x80 | ringtone 10 << 3 (0x50) | volume 5
  };
  EXPECT_THAT(std::span(b).subspan(1, 8), BytesAre(step0));
  EXPECT_EQ(b[1 + 56], 1);  // sensitivity
  EXPECT_EQ(b[1 + 57], 2);  // timeout
  EXPECT_EQ(b[1 + 58], 3);  // trigger
  // checksum: 0x13+0x02+0x0A+0x14+0x1E+0x05+0x05+0xD5 + 1+2+3 + 3*0xFF = 304 + 6 + 765 = 1075 = 0x0433
  EXPECT_EQ(b[1 + 62], 0x04);
  EXPECT_EQ(b[1 + 63], 0x33);
}

TEST(KuandoProtocol, ClampsPercentAndKeepAlive) {
  const Buffer b = encode(steady_colour({255, 101, 50}));
  EXPECT_EQ(b[1 + 2], 100);
  EXPECT_EQ(b[1 + 3], 100);
  EXPECT_EQ(b[1 + 4], 50);
  EXPECT_EQ(encode(keep_alive(99))[1], 0x8F);
}

TEST(KuandoProtocol, RoundTripsAllStepKinds) {
  Report r;
  r.steps[0] = Jump{1, 3, {100, 50, 0}, 10, 20, false, 15, 7};
  r.steps[1] = KeepAlive{8};
  r.steps[2] = Reset{};
  r.sensitivity = 9;
  const Buffer b = encode(r);
  auto back = decode_report(b);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(*back, r);
  auto bare = decode_report(std::span(b).subspan(1));
  ASSERT_TRUE(bare.ok());
  EXPECT_EQ(*bare, r);
}

TEST(KuandoProtocol, RejectsWrongChecksumShortAndBootloader) {
  Buffer b = encode(steady_colour({1, 2, 3}));
  b[64] ^= 0x01;
  auto bad_sum = decode_report(b);
  ASSERT_FALSE(bad_sum.ok());
  EXPECT_THAT(bad_sum.error().message(), HasSubstr("checksum"));

  auto short_buf = decode_report(std::span(b).first(40));
  ASSERT_FALSE(short_buf.ok());
  EXPECT_THAT(short_buf.error().message(), HasSubstr("expected 64 or 65 bytes, got 40"));

  // A bootloader step (opcode 4) with a correct checksum is still refused.
  std::vector<std::uint8_t> boot = buffer_with({0x40, 0, 0, 0, 0, 0, 0, 0}, 0x03, 0x3D);  // 0x40 + 765 = 0x033D
  auto refused = decode_report(boot);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.error().message(), HasSubstr("bootloader opcode refused"));

  // Padding other than FF FF FF (busylight-core's variant) with a matching checksum.
  std::vector<std::uint8_t> pad = buffer_with({0x10, 0, 0, 0, 0, 0, 0, 0}, 0x00, 0x10);
  pad[1 + 59] = pad[1 + 60] = pad[1 + 61] = 0x00;
  auto padding = decode_report(pad);
  ASSERT_FALSE(padding.ok());
  EXPECT_THAT(padding.error().message(), HasSubstr("padding"));
}

TEST(KuandoProtocol, KnowsAllUsbIds) {
  // Alpha 04D8:F848, 27BB:3BCA, 27BB:3BCB, 27BB:3BCE; Omega 27BB:3BCD, 27BB:3BCF (§3.4)
  int omegas = 0;
  for (const UsbId& id : kUsbIds) omegas += id.omega ? 1 : 0;
  EXPECT_EQ(kUsbIds.size(), 6U);
  EXPECT_EQ(omegas, 2);
}

}  // namespace
}  // namespace ae::fw::kuando
