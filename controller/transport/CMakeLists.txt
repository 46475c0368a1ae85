# SPDX-License-Identifier: GPL-2.0-or-later
# The real transports: the only code that includes hidapi, libusb, libmodbus or libola. A backend
# that is configured off (AE_WITH_HIDAPI/LIBUSB/MODBUS/OLA=OFF) is replaced by its *_disabled.cpp, which has
# the same API and fails every device call with "this build has no ... transport".
set(_ae_transport_sources transport_errors.cpp presence_tracker.cpp)
set(_ae_transport_libs)
foreach(backend "hidapi_link|hidapi::hidraw" "libusb_link|libusb::libusb" "libmodbus_link|modbus::modbus"
        "ola_link|ola::ola")
  string(REPLACE "|" ";" parts "${backend}")
  list(GET parts 0 source)
  list(GET parts 1 lib)
  if(TARGET ${lib})
    list(APPEND _ae_transport_sources ${source}.cpp)
    list(APPEND _ae_transport_libs ${lib})
  else()
    list(APPEND _ae_transport_sources ${source}_disabled.cpp)
  endif()
endforeach()
ae_add_module(transport
  SOURCES ${_ae_transport_sources}
  DEPS ae::firmware_iface ae::common_clock
  PRIVATE_DEPS ${_ae_transport_libs})
