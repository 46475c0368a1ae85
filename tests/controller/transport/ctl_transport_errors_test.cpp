// SPDX-License-Identifier: GPL-2.0-or-later
// The error texts of the HID transport, tested through the pure mapping (no hardware here).
#include <gtest/gtest.h>

#include <cerrno>

#include "controller/transport/presence_tracker.h"
#include "controller/transport/transport_errors.h"
#include "firmware_iface/link/usb_id.h"

namespace ae::controller {
namespace {

TEST(CtlTransportErrors, WriteToAGoneDeviceNamesTheDevice) {
  const Error e = hid_io_error("send feature report to", "blink1 2000ab12", ENODEV, "No such device");
  EXPECT_EQ(e.message(), "failed to send feature report to blink1 2000ab12: device gone (ENODEV)");
  EXPECT_EQ(e.kind(), ErrorKind::device_gone);
  EXPECT_EQ(errno_kind(ENODEV), ErrorKind::device_gone);
  EXPECT_EQ(errno_kind(EPIPE), ErrorKind::failed) << "a rejected request leaves the device there";
}

TEST(CtlTransportErrors, ErrnoKindsDecideReopenOrRetry) {
  EXPECT_EQ(errno_kind(ENXIO), ErrorKind::device_gone);
  EXPECT_EQ(errno_kind(ESHUTDOWN), ErrorKind::device_gone);
  EXPECT_EQ(errno_kind(ETIMEDOUT), ErrorKind::timeout);
  EXPECT_EQ(errno_kind(EIO), ErrorKind::io);
  EXPECT_EQ(errno_kind(EACCES), ErrorKind::failed);
  EXPECT_EQ(errno_kind(0), ErrorKind::failed);
  EXPECT_EQ(hid_io_error("read input report from", "kuando", ETIMEDOUT, "").kind(), ErrorKind::timeout);
  // The kind survives the context the driver and the writer add on the way up.
  EXPECT_EQ(hid_io_error("open", "x", ENODEV, "").context("failed to write x").kind(), ErrorKind::device_gone);
}

TEST(CtlTransportErrors, PermissionDeniedAndLibraryText) {
  EXPECT_EQ(hid_io_error("open", "kuando", EACCES, "").message(), "failed to open kuando: permission denied (EACCES)");
  EXPECT_EQ(hid_io_error("send output report to", "luxafor", EIO, "hid_write: short write").message(),
            "failed to send output report to luxafor: input/output error (EIO): hid_write: short write");
  EXPECT_EQ(hid_io_error("open", "x", 0, "").message(), "failed to open x: unknown error");
  EXPECT_EQ(errno_name(123456), "errno 123456");
}

TEST(CtlTransportErrors, UsbIdText) { EXPECT_EQ(to_string(UsbId{0x27B8, 0x01ED}), "27b8:01ed"); }

TEST(CtlPresenceTracker, ReportsArrivalsAndRemovalsOnItsPeriod) {
  std::vector<std::string> present = {"27b8:01ed/2000ab12"};
  PresenceTracker t{[&]() -> Result<std::vector<std::string>> { return present; }, std::chrono::milliseconds(2000)};
  const ClockTime t0 = std::chrono::seconds(10);
  auto c = t.tick(t0);
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ(c->at(0), (PresenceChange{PresenceChange::Kind::arrived, "27b8:01ed/2000ab12"}));
  present = {"20a0:41e5/BS1"};
  EXPECT_TRUE(t.tick(t0 + std::chrono::milliseconds(1000))->empty()) << "rescanned before the period";
  c = t.tick(t0 + std::chrono::milliseconds(2000));
  ASSERT_EQ(c->size(), 2u);
  EXPECT_EQ(c->at(0).kind, PresenceChange::Kind::arrived);
  EXPECT_EQ(c->at(1), (PresenceChange{PresenceChange::Kind::left, "27b8:01ed/2000ab12"}));
}

}  // namespace
}  // namespace ae::controller
