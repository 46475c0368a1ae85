# SPDX-License-Identifier: GPL-2.0-or-later
# ae_common_config: the one TOML config reader (toml++) and the one config-folder search.
ae_add_module(common_config
  SOURCES
    config.cpp
    config_dir.cpp
  DEPS ae::firmware_iface ae::common_files tomlplusplus::tomlplusplus fmt::fmt)
target_compile_definitions(ae_common_config PRIVATE AE_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_subdirectory(devices)
