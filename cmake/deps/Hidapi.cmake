# hidapi 0.13.1 (Debian libhidapi-dev), the hidraw backend.
if(TARGET hidapi::hidraw)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
add_library(hidapi::hidraw INTERFACE IMPORTED GLOBAL)
target_link_libraries(hidapi::hidraw INTERFACE PkgConfig::HIDAPI)
