// SPDX-License-Identifier: GPL-2.0-or-later
// Enumeration on a machine without lights (CI): the real hidapi and libusb paths run and come
// back empty or with a clear error, never a crash; opening a missing device names it.
#include <gtest/gtest.h>

#include "controller/transport/hidapi_link.h"
#include "controller/transport/libusb_link.h"

namespace ae::controller {
namespace {

const UsbId kNoSuchDevice{0x1209, 0xFFFE};

TEST(CtlEnumerate, HidapiFindsNoSuchDeviceAndSaysWhichIsMissing) {
  const UsbId filter[] = {kNoSuchDevice};
  auto list = hid_enumerate_devices(filter);
  ASSERT_TRUE(list.ok()) << list.error().message();
  EXPECT_TRUE(list->empty());
  auto link = HidapiLink::open({kNoSuchDevice, std::string("AE0001"), std::nullopt, std::nullopt}, "hid 1209:fffe AE0001");
  ASSERT_FALSE(link.ok());
  EXPECT_EQ(link.error().message(),
            "failed to open hid 1209:fffe AE0001: no hid device 1209:fffe serial AE0001 is connected");
}

TEST(CtlEnumerate, PresenceKeysUseSerialsNotPaths) {
  HidDeviceInfo d;
  d.id = {0x27B8, 0x01ED};
  d.serial = "2000ab12";
  d.path = "/dev/hidraw3";
  EXPECT_EQ(presence_key(d), "27b8:01ed/2000ab12");
  d.serial.clear();
  d.interface_number = 1;
  EXPECT_EQ(presence_key(d), "27b8:01ed/#1");
  const UsbId filter[] = {kNoSuchDevice};
  auto keys = hid_presence_keys(filter);
  ASSERT_TRUE(keys.ok());
  EXPECT_TRUE(keys->empty());
}

TEST(CtlEnumerate, LibusbContextEnumeratesOrFailsClearly) {
  auto ctx = UsbContext::create();
  if (!ctx) {
    EXPECT_EQ(ctx.error().message().rfind("failed to initialise libusb: ", 0), 0u) << ctx.error().message();
    return;
  }
  const UsbId filter[] = {kNoSuchDevice};
  auto list = (*ctx)->enumerate(filter);
  ASSERT_TRUE(list.ok()) << list.error().message();
  EXPECT_TRUE(list->empty());
  if ((*ctx)->hotplug_supported()) {
    EXPECT_TRUE((*ctx)->watch(filter).ok());
    EXPECT_TRUE((*ctx)->poll(std::chrono::milliseconds(1)).empty());
  } else {
    EXPECT_FALSE((*ctx)->watch(filter).ok());
  }
  UsbOpenSpec spec;
  spec.id = kNoSuchDevice;
  auto link = LibusbLink::open(*ctx, spec, "udmx");
  ASSERT_FALSE(link.ok());
  EXPECT_EQ(link.error().message(), "failed to open udmx: no usb device 1209:fffe is connected");
}

}  // namespace
}  // namespace ae::controller
