# libpng (Debian libpng-dev): PNG output with its pHYs resolution and PNG input for `verify`.
# Used directly rather than through OpenCV's imgcodecs, which links GDAL, HDF5 and ~140 shared
# libraries that every start of `edutainer` would pay to load.
if(TARGET PNG::PNG)
  return()
endif()
find_package(PNG REQUIRED)
