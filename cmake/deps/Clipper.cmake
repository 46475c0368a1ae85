# Clipper 6.4 (Debian libpolyclipping-dev): polygon boolean operations on an integer grid, exact by
# construction; the papercraft unfolder and its checker measure overlaps with it.
if(TARGET clipper::clipper)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
add_library(clipper::clipper INTERFACE IMPORTED GLOBAL)
target_link_libraries(clipper::clipper INTERFACE PkgConfig::POLYCLIPPING)
