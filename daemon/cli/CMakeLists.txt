# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerd: the thin main (arguments, the signalfd before any thread, the service's run loop).
if(NOT TARGET ae_daemon_service)
  return()
endif()
set(_edutainerd_deps ae::daemon_service CLI11::CLI11)
if(TARGET ae_daemon_api)
  list(APPEND _edutainerd_deps ae::daemon_api)
endif()
ae_add_executable(edutainerd SOURCES edutainerd.cpp DEPS ${_edutainerd_deps})
if(TARGET ae_daemon_api)
  target_compile_definitions(edutainerd PRIVATE AE_HAVE_API=1)
endif()
