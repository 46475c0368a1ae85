# libola 0.10 (Debian libola-dev): the Open Lighting Architecture client (StreamingClient).
if(TARGET ola::ola)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(OLA REQUIRED IMPORTED_TARGET libola)
add_library(ola::ola INTERFACE IMPORTED GLOBAL)
target_link_libraries(ola::ola INTERFACE PkgConfig::OLA)
