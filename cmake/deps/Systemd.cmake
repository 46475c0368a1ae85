# SPDX-License-Identifier: GPL-2.0-or-later
# libsystemd 252 (Debian libsystemd-dev): edutainerd's sd_notify (Type=notify, watchdog).
if(TARGET systemd::systemd)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(systemd::systemd INTERFACE IMPORTED GLOBAL)
target_link_libraries(systemd::systemd INTERFACE PkgConfig::SYSTEMD)
