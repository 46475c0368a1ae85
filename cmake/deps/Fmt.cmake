# libfmt (Debian libfmt-dev): std::format is not in GCC 12's library; fmt is its origin and API twin.
if(TARGET fmt::fmt)
  return()
endif()
find_package(fmt 9 REQUIRED)
