# SPDX-License-Identifier: GPL-2.0-or-later
# libFuzzer targets. Off unless AE_BUILD_FUZZ=ON with clang; tests/fuzz/run_fuzzers.sh configures
# such a build in its own folder and runs each target.
#
# A target is a function `void NAME(ae::fuzz::Input)` (tests/fuzz/fuzz_input.h) in a group's
# source file; each group is ONE ae_add_fuzz_targets entry at the end of this file, naming the
# modules its functions call. Those modules (and the ae_* modules they link, recursively) are
# rebuilt as instrumented copies (ae_X_fuzz), so the normal libraries stay uninstrumented and
# everything else in this build still links.
if(NOT AE_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "AE_BUILD_FUZZ needs clang (libFuzzer); fuzz targets skipped with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()

set(_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
add_custom_target(ae_fuzz)

# 1. ae_fuzz_instrumented(OUT module): OUT = an instrumented copy ae_<module>_fuzz of the static
#    library ae_<module>, linking the instrumented copies of its own ae_* static dependencies
#    and everything else (third-party targets, header-only ae modules) as it is.
function(ae_fuzz_instrumented out_var module)
  set(copy ae_${module}_fuzz)
  if(NOT TARGET ${copy})
    get_target_property(type ae_${module} TYPE)
    if(NOT type STREQUAL "STATIC_LIBRARY")
      set(${out_var} ae_${module} PARENT_SCOPE)  # header-only: compiled (and instrumented) by its users
      return()
    endif()
    get_target_property(sources ae_${module} SOURCES)
    get_target_property(dir ae_${module} SOURCE_DIR)
    set(abs_sources)
    foreach(src ${sources})
      if(IS_ABSOLUTE "${src}")
        list(APPEND abs_sources "${src}")
      else()
        list(APPEND abs_sources "${dir}/${src}")
      endif()
    endforeach()
    add_library(${copy} STATIC ${abs_sources})
    target_include_directories(${copy} PUBLIC ${PROJECT_SOURCE_DIR})
    target_compile_options(${copy} PRIVATE -fsanitize=fuzzer-no-link ${_fuzz_flags})
    get_target_property(defs ae_${module} COMPILE_DEFINITIONS)
    if(defs)
      target_compile_definitions(${copy} PRIVATE ${defs})
    endif()
    get_target_property(deps ae_${module} LINK_LIBRARIES)
    foreach(dep ${deps})
      if(dep MATCHES "^ae(::|_)(.+)$")
        set(dep_module ${CMAKE_MATCH_2})
        if(dep_module STREQUAL "warnings" OR dep_module STREQUAL "warnings_iface")
          target_link_libraries(${copy} PRIVATE ae_${dep_module})
          continue()
        endif()
        ae_fuzz_instrumented(dep_copy ${dep_module})
        target_link_libraries(${copy} PUBLIC ${dep_copy})
      elseif(dep)
        target_link_libraries(${copy} PUBLIC ${dep})
      endif()
    endforeach()
  endif()
  set(${out_var} ${copy} PARENT_SCOPE)
endfunction()

# 2. ae_add_fuzz_targets(GROUP g SOURCES a.cpp MODULES m... TARGETS t...): the group's sources
#    compiled once (instrumented) into ae_fuzz_g, and one executable fuzz_t per target, whose
#    fuzz_main.cpp calls ae::fuzz::t.
function(ae_add_fuzz_targets)
  cmake_parse_arguments(ARG "" "GROUP" "SOURCES;MODULES;TARGETS" ${ARGN})
  set(group_lib ae_fuzz_${ARG_GROUP})
  add_library(${group_lib} STATIC ${ARG_SOURCES})
  target_include_directories(${group_lib} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${group_lib} PRIVATE -fsanitize=fuzzer-no-link ${_fuzz_flags})
  target_link_libraries(${group_lib} PRIVATE ae_warnings)
  foreach(module ${ARG_MODULES})
    ae_fuzz_instrumented(copy ${module})
    target_link_libraries(${group_lib} PUBLIC ${copy})
  endforeach()
  foreach(name ${ARG_TARGETS})
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE AE_FUZZ_FN=${name})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${_fuzz_flags})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${_fuzz_flags})
    target_link_libraries(fuzz_${name} PRIVATE ${group_lib} ae_warnings)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(ae_fuzz fuzz_${name})
  endforeach()
endfunction()

# 3. The groups, one entry each.
ae_add_fuzz_targets(GROUP firmware SOURCES decoders.cpp MODULES firmware_iface TARGETS
  blink1_command blink1_colour_reply blink1_version_reply
  blinkstick_command blinkstick_replies
  luxafor_command
  kuando_report
  embrava_command
  delcom_command delcom_firmware_info
  udmx_request dmx_fixture_slots
  edutainer_lamp_set_levels edutainer_lamp_watchdog edutainer_lamp_status
  edutainer_lamp_modbus_set_levels edutainer_lamp_modbus_watchdog edutainer_lamp_modbus_status
  modbus_decode_colour)
ae_add_fuzz_targets(GROUP pipeline SOURCES pipeline_targets.cpp MODULES mesh volume TARGETS
  mesh_vtk_legacy mesh_vtp mesh_header_counts volume_plist volume_tar volume_gunzip volume_inv3)
ae_add_fuzz_targets(GROUP config SOURCES config_targets.cpp MODULES common_config device_configs recipe TARGETS
  config_parse modbus_map_parse catalogue_parse dmx_fixture_profiles recipe_parse)
ae_add_fuzz_targets(GROUP print SOURCES print_targets.cpp MODULES print TARGETS print_cmyk_pdf)
ae_add_fuzz_targets(GROUP show SOURCES show_targets.cpp MODULES show TARGETS show_parse)
ae_add_fuzz_targets(GROUP api SOURCES api_targets.cpp MODULES daemon_api_routes TARGETS api_reveal_json api_route)
