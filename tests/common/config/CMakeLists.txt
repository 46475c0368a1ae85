# SPDX-License-Identifier: GPL-2.0-or-later
ae_add_test(common_config_test SOURCES config_test.cpp config_dir_test.cpp DEPS ae::common_config LABELS common)
ae_add_test(device_configs_test SOURCES device_configs_test.cpp led_emission_test.cpp DEPS ae::device_configs LABELS common)
# The config-file test reads configs/devices from $AE_SOURCE_DIR, else from this source tree.
target_compile_definitions(device_configs_test PRIVATE AE_CONFIGURED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
