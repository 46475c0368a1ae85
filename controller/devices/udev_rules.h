// SPDX-License-Identifier: GPL-2.0-or-later
// udev rules generated from the catalogue (devices.md §8): for every HID device a rule for
// SUBSYSTEM=="usb" (libusb) and one for KERNEL=="hidraw*" (hidapi); raw-USB devices get the usb
// rule. Access is by group (GROUP + MODE 0660), which serves a system service; TAG+="uaccess"
// would only serve a logged-in seat user.
#pragma once

#include <string>

#include "controller/devices/catalogue.h"

namespace ae::controller {

inline constexpr const char* kUdevRulesFile = "70-edutainer-lights.rules";
inline constexpr const char* kDefaultLightsGroup = "edutainer-lights";

/// The whole rules file; deterministic (catalogue order, no dates) so the committed copy can be
/// checked for staleness. @param[in] group  the owning group of the device nodes
[[nodiscard]] std::string generate_udev_rules(const Catalogue& catalogue, const std::string& group);

}  // namespace ae::controller
