# libmodbus 3.1.6 (Debian libmodbus-dev).
if(TARGET modbus::modbus)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_library(modbus::modbus INTERFACE IMPORTED GLOBAL)
target_link_libraries(modbus::modbus INTERFACE PkgConfig::MODBUS)
