# libusb 1.0.26 (Debian libusb-1.0-0-dev).
if(TARGET libusb::libusb)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
add_library(libusb::libusb INTERFACE IMPORTED GLOBAL)
target_link_libraries(libusb::libusb INTERFACE PkgConfig::LIBUSB)
