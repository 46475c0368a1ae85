# SPDX-License-Identifier: GPL-2.0-or-later
# daemon_service_test: the service's parts and a Service in process; daemon_e2e_test: edutainerd
# as a process against edutainer-sim (over 2 s each for some: label slow).
if(NOT TARGET ae_daemon_service)
  return()
endif()
ae_add_test(daemon_service_test SOURCES daemon_service_test.cpp DEPS ae::daemon_service LABELS daemon TIMEOUT 60)
ae_add_test(daemon_e2e_test SOURCES daemon_e2e_test.cpp DEPS ae::daemon_service LABELS "daemon;slow" TIMEOUT 120)
# daemon_light_log_chain_test: a print2d print, edutainerd on edutainer-sim, edutainer verify --light-log.
ae_add_test(daemon_light_log_chain_test SOURCES daemon_light_log_chain_test.cpp LABELS "daemon;slow" TIMEOUT 120)
add_dependencies(daemon_light_log_chain_test edutainer edutainerd edutainer-sim)
if(AE_WITH_HTTP AND TARGET httplib::httplib)
  add_dependencies(daemon_light_log_chain_test edutainerctl)
  target_compile_definitions(daemon_light_log_chain_test PRIVATE AE_HAVE_HTTP=1)
endif()
if(AE_WITH_SYSTEMD)
  target_compile_definitions(daemon_service_test PRIVATE AE_HAVE_SYSTEMD=1)
  target_compile_definitions(daemon_e2e_test PRIVATE AE_HAVE_SYSTEMD=1)
endif()
if(AE_WITH_HTTP AND TARGET httplib::httplib)
  ae_add_test(daemon_api_e2e_test SOURCES daemon_api_e2e_test.cpp DEPS httplib::httplib nlohmann_json::nlohmann_json
    LABELS "daemon;slow" TIMEOUT 120)
endif()
# daemon_browser_e2e_test: the staff page in headless chromium against edutainerd on two sims
# (chromium, chromedriver, python3-selenium; the daemon's API needs AE_WITH_HTTP).
if(AE_WITH_HTTP)
  ae_add_test(daemon_browser_e2e_test SOURCES daemon_browser_e2e_test.cpp DEPS ae::daemon_service
    LABELS "daemon;slow" TIMEOUT 180)
endif()
# daemon_garbage_e2e_test: one of two Modbus units answering garbage through a proxy (the state
# read over the API, so it needs AE_WITH_HTTP).
if(AE_WITH_HTTP AND TARGET httplib::httplib)
  ae_add_test(daemon_garbage_e2e_test SOURCES daemon_garbage_e2e_test.cpp
    DEPS httplib::httplib nlohmann_json::nlohmann_json LABELS "daemon;slow" TIMEOUT 180)
endif()
# daemon_load_e2e_test: 200 concurrent HTTP clients against edutainerd on loopback.
if(AE_WITH_HTTP AND TARGET httplib::httplib)
  ae_add_test(daemon_load_e2e_test SOURCES daemon_load_e2e_test.cpp
    DEPS httplib::httplib nlohmann_json::nlohmann_json LABELS "daemon;slow" TIMEOUT 120)
endif()
