# OSMesa (Debian libosmesa6-dev, Mesa 22.3 llvmpipe). Link only libOSMesa: it exports its own gl*.
if(TARGET osmesa::osmesa)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(osmesa::osmesa INTERFACE IMPORTED GLOBAL)
target_link_libraries(osmesa::osmesa INTERFACE PkgConfig::OSMESA)
target_compile_definitions(osmesa::osmesa INTERFACE AE_HAVE_OSMESA=1 GL_GLEXT_PROTOTYPES=1)
