# toml++ (Debian libtomlplusplus-dev): recipes and device maps; keeps source line/column for errors.
if(TARGET tomlplusplus::tomlplusplus)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED GLOBAL)
target_link_libraries(tomlplusplus::tomlplusplus INTERFACE PkgConfig::TOMLPP)
