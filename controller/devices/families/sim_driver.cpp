// SPDX-License-Identifier: GPL-2.0-or-later
// A virtual light (`sim:NAME`): keeps its state in memory, never fails.
// The driver is encoder + link, nothing else: bytes come only from the firmware_iface encoder.
#include <algorithm>

#include "controller/devices/drivers.h"

namespace ae::controller {

namespace {

// ---- sim:NAME ----------------------------------------------------------------------------------
class SimDriver final : public Driver {
 public:
  explicit SimDriver(std::string name) : name_{std::move(name)} {
    caps_.channel_max = fw::kLevelMax;
    caps_.colour_order = "rgbw";
    caps_.has_white = true;
    caps_.device_fade = true;
    caps_.max_device_fade = Millis(3600000);
    caps_.readable = true;
  }
  const std::string& name() const override { return name_; }
  const Capabilities& capabilities() const override { return caps_; }
  Status open() override {
    open_ = true;
    return ok();
  }
  void close() override { open_ = false; }
  bool is_open() const override { return open_; }
  Status write(const Frame& f) override {
    colour_ = f.colour;
    return ok();
  }
  Status keep_alive() override { return ok(); }
  Result<fw::Rgbw16> read() override { return colour_; }

 private:
  std::string name_;
  Capabilities caps_;
  bool open_ = false;
  fw::Rgbw16 colour_{};
};

}  // namespace

std::unique_ptr<Driver> make_sim_driver(std::string name) { return std::make_unique<SimDriver>(std::move(name)); }

}  // namespace ae::controller
