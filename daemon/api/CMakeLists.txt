# SPDX-License-Identifier: GPL-2.0-or-later
# The daemon's control API. daemon_api_routes: the pure part (request -> answer, the reveal JSON,
# listen address and token file), no HTTP library, fuzzed. daemon_api: the HTTP server and the
# staff page around it (cpp-httplib; without AE_WITH_HTTP, a stub whose start() fails saying so).
ae_add_module(daemon_api_routes SOURCES reveal_json.cpp routes.cpp access.cpp
  DEPS ae::show ae::firmware_iface ae::common_files nlohmann_json::nlohmann_json)

# The staff page, embedded as a raw string: edit staff/index.html, the build regenerates the source.
set(_staff_html ${CMAKE_CURRENT_SOURCE_DIR}/staff/index.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_staff_html})
file(READ ${_staff_html} AE_STAFF_HTML)
if(AE_STAFF_HTML MATCHES "\\)AE_STAFF_PAGE\"")
  message(FATAL_ERROR "staff/index.html must not contain the raw string's end marker )AE_STAFF_PAGE\"")
endif()
configure_file(staff_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/staff_page.cpp @ONLY)

if(AE_WITH_HTTP)
  ae_add_module(daemon_api SOURCES http_api.cpp ${CMAKE_CURRENT_BINARY_DIR}/staff_page.cpp
    DEPS ae::daemon_api_routes PRIVATE_DEPS httplib::httplib)
  target_compile_definitions(ae_daemon_api PUBLIC AE_HAVE_HTTP=1)
else()
  ae_add_module(daemon_api SOURCES http_api_disabled.cpp ${CMAKE_CURRENT_BINARY_DIR}/staff_page.cpp
    DEPS ae::daemon_api_routes)
endif()
