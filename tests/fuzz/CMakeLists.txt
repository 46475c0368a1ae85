# SPDX-License-Identifier: GPL-2.0-or-later
# libFuzzer targets, one per decoder (firmware_iface). Off unless AE_BUILD_FUZZ=ON with clang;
# tests/fuzz/run_fuzzers.sh configures such a build in its own folder and runs each target.
if(NOT AE_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "AE_BUILD_FUZZ needs clang (libFuzzer); fuzz targets skipped with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

# 1. An instrumented copy of ae_firmware_iface, so the normal library stays uninstrumented and
#    everything else in this build still links.
get_target_property(_fw_sources ae_firmware_iface SOURCES)
get_target_property(_fw_dir ae_firmware_iface SOURCE_DIR)
set(_fw_abs_sources)
foreach(src ${_fw_sources})
  if(IS_ABSOLUTE "${src}")
    list(APPEND _fw_abs_sources "${src}")
  else()
    list(APPEND _fw_abs_sources "${_fw_dir}/${src}")
  endif()
endforeach()
set(_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
add_library(ae_firmware_iface_fuzz STATIC ${_fw_abs_sources} decoders.cpp)
target_include_directories(ae_firmware_iface_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ae_firmware_iface_fuzz PRIVATE -fsanitize=fuzzer-no-link ${_fuzz_flags})
target_link_libraries(ae_firmware_iface_fuzz PRIVATE ae_warnings)

# 2. One executable per decoder: fuzz_main.cpp calls the function (decoders.cpp, compiled once
#    into the library above) named by AE_FUZZ_FN.
set(AE_FUZZ_DECODERS
  blink1_command blink1_colour_reply blink1_version_reply
  blinkstick_command blinkstick_replies
  luxafor_command
  kuando_report
  embrava_command
  delcom_command delcom_firmware_info
  udmx_request dmx_fixture_slots
  edutainer_lamp_set_levels edutainer_lamp_watchdog edutainer_lamp_status
  edutainer_lamp_modbus_set_levels edutainer_lamp_modbus_watchdog edutainer_lamp_modbus_status
  modbus_map_parse modbus_decode_colour
  catalogue_parse)
# Config readers (config_targets.cpp): the one TOML reader and the device files, instrumented;
# the recipe reader linked as built (it pulls in the pipeline).
set(AE_FUZZ_CONFIG_TARGETS config_parse modbus_map_parse catalogue_parse dmx_fixture_profiles recipe_parse)
set(_cfg_abs_sources)
foreach(lib ae_common_config ae_device_configs)
  get_target_property(_srcs ${lib} SOURCES)
  get_target_property(_dir ${lib} SOURCE_DIR)
  foreach(src ${_srcs})
    list(APPEND _cfg_abs_sources "${_dir}/${src}")
  endforeach()
endforeach()
add_library(ae_config_fuzz STATIC ${_cfg_abs_sources} config_targets.cpp)
target_include_directories(ae_config_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ae_config_fuzz PRIVATE AE_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
target_compile_options(ae_config_fuzz PRIVATE -fsanitize=fuzzer-no-link ${_fuzz_flags})
target_link_libraries(ae_config_fuzz PUBLIC ae_firmware_iface_fuzz tomlplusplus::tomlplusplus fmt::fmt ae::recipe
                      PRIVATE ae_warnings)
list(APPEND AE_FUZZ_DECODERS config_parse dmx_fixture_profiles recipe_parse)

add_custom_target(ae_fuzz)
foreach(name ${AE_FUZZ_DECODERS})
  add_executable(fuzz_${name} fuzz_main.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE AE_FUZZ_FN=ae::fuzz::${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${_fuzz_flags})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${_fuzz_flags})
  if(name IN_LIST AE_FUZZ_CONFIG_TARGETS)
    target_link_libraries(fuzz_${name} PRIVATE ae_config_fuzz ae_firmware_iface_fuzz ae_warnings)
  else()
    target_link_libraries(fuzz_${name} PRIVATE ae_firmware_iface_fuzz ae_warnings)
  endif()
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(ae_fuzz fuzz_${name})
endforeach()
