# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(app_light_sets_test SOURCES light_sets_test.cpp DEPS ae::app)
# The ink chooser on hand-made scenes: no rendering, each test well under a second.
ae_add_test(app_plan_test SOURCES plan_test.cpp DEPS ae::app)
# The light-log reader and step splitter (pure), and verify --light-log on a hand-made print folder.
ae_add_test(app_light_log_test SOURCES light_log_test.cpp DEPS ae::app fmt::fmt)
ae_add_test(app_verify_light_log_test SOURCES verify_light_log_test.cpp DEPS ae::app fmt::fmt nlohmann_json::nlohmann_json opencv::opencv opencv::imgcodecs)
# verify on hand-written net folders (the hand-made cube net of tests/pipeline/papercraft/hand_nets.h).
ae_add_test(app_verify_net_dir_test SOURCES verify_net_dir_test.cpp DEPS ae::app fmt::fmt nlohmann_json::nlohmann_json)
# The unfold run with a hand-made unfolder (tests/pipeline/papercraft/net_fixtures.h).
ae_add_test(app_unfold_test SOURCES unfold_test.cpp DEPS ae::app nlohmann_json::nlohmann_json)
# `edutainer papercraft` end to end on two spheres at 72 dpi, and verify_papercraft on its folder broken every way.
ae_add_test(app_papercraft_test SOURCES papercraft_test.cpp DEPS ae::app_papercraft ae::common_files LABELS slow)
# The same on the pelvis example (real data).
ae_add_test(app_papercraft_pelvis_test SOURCES papercraft_pelvis_test.cpp DEPS ae::app_papercraft LABELS shared_data slow)
