# SPDX-License-Identifier: GPL-2.0-or-later
# The running daemon over the show engine and controller/devices (never a transport); its
# executable is daemon/cli. libsystemd is optional (AE_WITH_SYSTEMD); so are, until their branches
# land, the HTTP API (ae_daemon_api) and visitor buttons (controller/devices/button.h).
if(NOT TARGET ae_show)
  message(STATUS "edutainerd: not built (daemon/show is not there yet)")
  return()
endif()
ae_add_module(daemon_service
  SOURCES button_poller.cpp frame_timer.cpp light_pool.cpp log.cpp notify.cpp service.cpp signals.cpp state_json.cpp
  DEPS ae::show ae::devices ae::common_clock nlohmann_json::nlohmann_json Threads::Threads)
if(AE_WITH_SYSTEMD)
  target_link_libraries(ae_daemon_service PRIVATE systemd::systemd)
  target_compile_definitions(ae_daemon_service PRIVATE AE_HAVE_SYSTEMD=1)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/controller/devices/button.h)
  target_compile_definitions(ae_daemon_service PUBLIC AE_HAVE_BUTTON=1)
endif()
