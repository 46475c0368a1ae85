# zlib: VTP compressed blocks, the example's gzip tar.
if(TARGET ZLIB::ZLIB)
  return()
endif()
find_package(ZLIB REQUIRED)
