# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(ctl_transport_errors_test SOURCES ctl_transport_errors_test.cpp DEPS ae::transport)
# Tests of a backend are built only with it (AE_WITH_HIDAPI/LIBUSB/MODBUS).
if(TARGET hidapi::hidraw AND TARGET libusb::libusb)
  ae_add_test(ctl_enumerate_test SOURCES ctl_enumerate_test.cpp DEPS ae::transport)
endif()
# Against a real olad the test starts itself, twice (AE_WITH_OLA; Debian ola): slow.
if(TARGET ola::ola)
  ae_add_test(ctl_ola_test SOURCES ctl_ola_test.cpp DEPS ae::devices ae::common_files ola::ola LABELS slow TIMEOUT 60)
endif()
if(NOT TARGET modbus::modbus)
  return()
endif()
ae_add_test(ctl_modbus_link_test SOURCES ctl_modbus_link_test.cpp DEPS ae::devices modbus::modbus TIMEOUT 60)
# Against the project's own Modbus slave: only when it is built (AE_BUILD_SIM).
if(TARGET edutainer-sim)
  ae_add_test(ctl_sim_interop_test SOURCES ctl_sim_interop_test.cpp DEPS ae::devices TIMEOUT 60)
  add_dependencies(ctl_sim_interop_test edutainer-sim)
endif()
