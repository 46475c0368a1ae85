# SPDX-License-Identifier: GPL-2.0-or-later
# Anatomical Edutainer: one library per area, thin executables.
# Each area folder adds the modules it has (see cmake/AeModule.cmake); the dependency rules
# between areas are in docs/architecture.md.
cmake_minimum_required(VERSION 3.25)
project(AnatomicalEdutainer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# 1. Options: one per optional backend.
option(AE_WITH_OSMESA "Offscreen GL rendering through OSMesa (else the CPU renderer only)" ON)
option(AE_WITH_HIDAPI "USB HID transport through hidapi" ON)
option(AE_WITH_LIBUSB "Raw USB transport through libusb" ON)
option(AE_WITH_MODBUS "Modbus TCP/RTU transport through libmodbus" ON)
option(AE_BUILD_SIM "Virtual devices and the optical simulator" ON)
option(AE_BUILD_TESTS "GoogleTest unit and integration tests" ON)
option(AE_BUILD_BENCH "Benchmarks under tests/bench (not part of ctest)" ON)
option(AE_BUILD_FUZZ "libFuzzer targets (needs clang)" OFF)
option(AE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(AE_SANITIZE "Build with address + undefined behaviour sanitizers" OFF)
set(AE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real test data (tests skip cleanly where it is absent)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(AeModule)
include(AeWarnings)

# 2. Third-party dependencies: one file each, all from Debian packages.
include(deps/Threads)
include(deps/Fmt)
include(deps/Json)
include(deps/Toml)
include(deps/CLI11)
include(deps/OpenMesh)
include(deps/OpenCV)
include(deps/ZLIB)
include(deps/PNG)
include(deps/Hpdf)
if(AE_WITH_OSMESA)
  include(deps/OSMesa)
endif()
if(AE_WITH_HIDAPI)
  include(deps/Hidapi)
endif()
if(AE_WITH_LIBUSB)
  include(deps/Libusb)
endif()
if(AE_WITH_MODBUS)
  include(deps/Modbus)
endif()
if(AE_BUILD_TESTS)
  include(deps/GTest)
  enable_testing()
endif()

# 3. Areas, lowest layer first.
add_subdirectory(firmware_iface)
add_subdirectory(sim)
add_subdirectory(controller)
add_subdirectory(pipeline)
if(AE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
