// SPDX-License-Identifier: GPL-2.0-or-later
// The base of every HID family driver (controller/devices/families/<family>_driver.cpp).
#pragma once

#include <string>
#include <utility>

#include "controller/devices/drivers.h"

namespace ae::controller {

/// The part every HID driver shares: its name, capabilities and link (open, close, is_open),
/// no keep-alive and no read-back unless the family overrides them. A family driver derives
/// from it and adds write() (and keep_alive()/read() where the device has them).
class HidDriverBase : public Driver {
 public:
  HidDriverBase(LinkProvider& links, HidDriverSpec spec, Capabilities caps)
      : links_{links}, spec_{std::move(spec)}, caps_{std::move(caps)} {}
  const std::string& name() const override { return spec_.name; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    return slot_.reopen(links_.open_hid(spec_.target, spec_.name));
  }
  void close() override { slot_.close(); }
  bool is_open() const override { return slot_.is_open(); }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override { return fail("failed to read " + spec_.name + ": the device cannot report its colour"); }

 protected:
  HidLink& link() { return slot_.link(); }
  [[nodiscard]] Error not_open() const { return fail("failed to write " + spec_.name + ": not open"); }
  /// RGB-only lamps show white as R+G+B.
  static fw::Rgbw16 rgb_only(fw::Rgbw16 c) { return fw::fold_white(c); }
  /// Get feature report `id` of `size` bytes and decode it with the family's `decode`
  /// (a Result-returning decoder); either error gains "failed to read NAME".
  template <typename Decode>
  [[nodiscard]] auto read_feature(std::uint8_t id, std::size_t size, Decode decode) -> decltype(decode(Bytes{})) {
    auto reply = link().get_feature(id, size);
    if (!reply) return reply.error().context("failed to read " + name());
    return decode(*reply).context("failed to read " + name());
  }

 private:
  LinkProvider& links_;
  HidDriverSpec spec_;
  Capabilities caps_;
  LinkSlot<HidLink> slot_;
};

}  // namespace ae::controller
