# CGAL 5.5 (Debian libcgal-dev), header-only: the AABB tree that answers closest-point queries on
# the structures when the paper mesh is shrink-wrapped (pipeline/papercraft). Only that module's
# closest-point file includes it, so its long compile stays in one translation unit.
if(TARGET CGAL::CGAL)
  return()
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
