# SPDX-License-Identifier: GPL-2.0-or-later
# The device model: addresses, catalogue, drivers (encoder + link), registry, per-device writer.
ae_add_module(devices
  SOURCES
    address.cpp
    backoff.cpp
    button.cpp
    catalogue.cpp
    families/blink1_driver.cpp
    families/blinkstick_driver.cpp
    families/delcom_driver.cpp
    families/edutainer_lamp_driver.cpp
    families/embrava_driver.cpp
    families/kuando_driver.cpp
    families/luxafor_driver.cpp
    families/modbus_map_driver.cpp
    families/ola_driver.cpp
    families/sim_driver.cpp
    families/udmx_driver.cpp
    light.cpp
    recording_links.cpp
    registry.cpp
    system_links.cpp
    udev_rules.cpp
    writer.cpp
    writer_thread.cpp
  DEPS ae::transport ae::firmware_iface ae::common_clock ae::common_files ae::device_configs Threads::Threads)
target_compile_definitions(ae_devices PRIVATE AE_SOURCE_DEVICES_DIR="${PROJECT_SOURCE_DIR}/configs/devices")
