# SPDX-License-Identifier: GPL-2.0-or-later
# Pure wire protocols and the abstract links: the standard library only, no I/O.
# core/ and link/ are header-only; every device family adds its protocol source here.
ae_add_module(firmware_iface
  SOURCES
    modbus_map.cpp
    devices/config/catalogue.cpp
    devices/blink1/blink1_protocol.cpp
    devices/blinkstick/blinkstick_protocol.cpp
    devices/luxafor/luxafor_protocol.cpp
    devices/kuando/kuando_protocol.cpp
    devices/embrava/embrava_protocol.cpp
    devices/delcom/delcom_protocol.cpp
    devices/udmx/udmx_protocol.cpp
    devices/udmx/dmx_fixture.cpp
    devices/edutainer_lamp/edutainer_lamp_protocol.cpp)
