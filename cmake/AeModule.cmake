# SPDX-License-Identifier: GPL-2.0-or-later
# Wrapper functions that every module and test folder uses, so the per-folder CMakeLists stay short.

# ae_add_module(NAME SOURCES a.cpp b.cpp [HEADER_ONLY] DEPS target...)
# A static library named ae_NAME with the project root on its include path
# (so includes read "pipeline/mesh/tri_mesh.h").
function(ae_add_module name)
  cmake_parse_arguments(ARG "HEADER_ONLY" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(target ae_${name})
  if(ARG_HEADER_ONLY)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} INTERFACE ${ARG_DEPS} ae_warnings_iface)
  else()
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} ae_warnings)
  endif()
  add_library(ae::${name} ALIAS ${target})
endfunction()

# ae_add_executable(NAME SOURCES main.cpp DEPS ae::x ...)
function(ae_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} ae_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

# ae_test_locations(TARGET): compile in the source folder, the executables' folder and the shared
# data folder that tests/support/paths.h falls back to when AE_SOURCE_DIR, AE_BIN_DIR and
# AE_SHARED_DATA are not set (a test or benchmark run by hand). The one place these are defined.
function(ae_test_locations target)
  target_compile_definitions(${target} PRIVATE
    AE_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AE_TEST_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
    AE_TEST_SHARED_DATA="${AE_SHARED_DATA}")
endfunction()

# ae_add_test(NAME SOURCES x_test.cpp DEPS ae::x ... [LABELS a;b] [TIMEOUT s])
# One GoogleTest binary; every TEST becomes a CTest test. Tests find real data through the
# AE_SHARED_DATA environment variable and the binaries through AE_BIN_DIR.
function(ae_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} ae_test_support GTest::gtest_main GTest::gmock ae_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # The same locations compiled in, for running a test binary by hand outside ctest.
  ae_test_locations(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  # gtest_discover_tests (CMake 3.25) splits list-valued PROPERTIES, so only the first variable of
  # ENVIRONMENT would survive and an empty LABELS eats the next keyword. Set them in a CTest
  # include file that runs after discovery, over the discovered test list.
  set(env "AE_SHARED_DATA=${AE_SHARED_DATA};AE_SOURCE_DIR=${PROJECT_SOURCE_DIR};AE_BIN_DIR=${PROJECT_BINARY_DIR}/bin;LP_NUM_THREADS=2;GALLIUM_DRIVER=llvmpipe;MESA_SHADER_CACHE_DISABLE=true")
  set(env_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_env.cmake")
  set(content "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT \"${env}\")\n")
  if(ARG_LABELS)
    string(APPEND content "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n")
  endif()
  string(APPEND content "endif()\n")
  file(WRITE "${env_file}" "${content}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${env_file}")
endfunction()

# ae_add_bench(NAME SOURCES x_bench.cpp DEPS ...): a plain executable under build/bench, never in ctest.
function(ae_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} ae_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/*.h without gtest
  ae_test_locations(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

# ae_add_present_subdirectories(a b c): add the listed subfolders that have a CMakeLists.txt,
# so a module can land without editing its parent.
function(ae_add_present_subdirectories)
  foreach(dir ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
