// SPDX-License-Identifier: GPL-2.0-or-later
// udev rules generated from the catalogue (devices.md §8): for every HID device a rule for
// SUBSYSTEM=="usb" (libusb) and one for KERNEL=="hidraw*" (hidapi); raw-USB devices get the usb
// rule. Access is by group (GROUP + MODE 0660), which serves a system service; TAG+="uaccess"
// would only serve a logged-in seat user.
#pragma once

#include <string>
#include <string_view>

#include "controller/devices/catalogue.h"

namespace ae::controller {

inline constexpr const char* kUdevRulesFile = "70-edutainer-lights.rules";
inline constexpr const char* kDefaultLightsGroup = "edutainer-lights";

/// A group name as useradd/groupadd accept it portably: a lowercase letter or '_', then up to
/// 31 lowercase letters, digits, '_' or '-'. The text the help and the errors show.
inline constexpr const char* kGroupNameForm = "a lowercase letter or _, then up to 31 of a-z, 0-9, _ and -";
[[nodiscard]] bool valid_group_name(std::string_view group);

/// The whole rules file; deterministic (catalogue order, no dates) so the committed copy can be
/// checked for staleness. The file is installed as root and udev runs what it says, so every
/// value that goes into it is checked first: the group (valid_group_name) and the catalogue's
/// names and USB strings (printable, without '"', '\\' or line breaks). Anything else is an
/// ErrorKind::invalid_input error naming the value, and no rules are made.
/// @param[in] group  the owning group of the device nodes
[[nodiscard]] Result<std::string> generate_udev_rules(const Catalogue& catalogue, const std::string& group);

}  // namespace ae::controller
