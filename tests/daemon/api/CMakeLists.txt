# SPDX-License-Identifier: GPL-2.0-or-later
# edutainerd's API (daemon/api) and edutainerctl's daemon commands, all against FakeControl.
ae_add_test(api_routes_test SOURCES reveal_json_test.cpp routes_test.cpp access_test.cpp DEPS ae::daemon_api_routes)
if(AE_WITH_HTTP)
  ae_add_test(api_http_test SOURCES http_api_test.cpp DEPS ae::daemon_api httplib::httplib)
  ae_add_test(api_ctl_test SOURCES ctl_daemon_commands_test.cpp DEPS ae::daemon_api ae::ctl_daemon_commands)
  # 200 concurrent clients; a headless chromium: seconds each, so labelled slow.
  ae_add_test(api_http_load_test SOURCES http_load_test.cpp DEPS ae::daemon_api httplib::httplib LABELS slow)
  ae_add_test(api_staff_page_test SOURCES staff_page_test.cpp DEPS ae::daemon_api LABELS slow)
endif()
