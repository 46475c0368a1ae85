# SPDX-License-Identifier: GPL-2.0-or-later
# ae_device_configs: the catalogue, Modbus maps and DMX fixtures read through ae_common_config
# into firmware_iface's values. Below sim, controller and optics, so all three may read them.
ae_add_module(device_configs
  SOURCES
    catalogue.cpp
    modbus_map.cpp
    dmx_fixtures.cpp
    led_emission.cpp
  DEPS ae::common_config ae::firmware_iface PRIVATE_DEPS fmt::fmt)
