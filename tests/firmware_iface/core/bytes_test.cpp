// SPDX-License-Identifier: GPL-2.0-or-later
// ByteWriter in the no-exception layer: a fixed report never grows and take() never throws.
#include "firmware_iface/core/bytes.h"

#include <gtest/gtest.h>


namespace ae {
namespace {

TEST(FwCoreBytes, FixedWriterPadsToItsSize) {
  ByteWriter w{4};
  w.u8(0x01).u16be(0x0203);
  EXPECT_EQ(w.take(), (Bytes{0x01, 0x02, 0x03, 0x00}));
  EXPECT_EQ(w.overflow(), 0u);
}

TEST(FwCoreBytes, WritingPastAFixedReportIsCountedNotThrown) {
  ByteWriter w{2};
  w.u8(1).u8(2).u8(3).u16le(0x0405);
  EXPECT_EQ(w.overflow(), 3u);
  Bytes out;
  EXPECT_NO_THROW(out = w.take());  // NDEBUG here: the release behaviour
  EXPECT_EQ(out, (Bytes{1, 2})) << "a fixed-size report never grows past its size";
}

TEST(FwCoreBytes, PadPastAFixedReportIsCounted) {
  ByteWriter w{3};
  w.u8(9).pad_to(8);
  EXPECT_EQ(w.overflow(), 5u);
  EXPECT_EQ(w.take(), (Bytes{9, 0, 0}));
}

TEST(FwCoreBytes, GrowingWriterHasNoLimit) {
  ByteWriter w;
  w.u32be(0x01020304).pad_to(6).u8(7);
  EXPECT_EQ(w.take(), (Bytes{1, 2, 3, 4, 0, 0, 7}));
}

}  // namespace
}  // namespace ae
