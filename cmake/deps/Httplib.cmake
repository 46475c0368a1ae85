# cpp-httplib 0.11 (Debian libcpp-httplib-dev): edutainerd's HTTP API, edutainerctl's client.
# Debian ships it compiled (libcpp-httplib.so) with OpenSSL, zlib and brotli support; the header's
# class layouts depend on those CPPHTTPLIB_* defines, so its pkg-config Cflags must come along.
if(TARGET httplib::httplib)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(httplib::httplib INTERFACE IMPORTED GLOBAL)
target_link_libraries(httplib::httplib INTERFACE PkgConfig::HTTPLIB Threads::Threads)
