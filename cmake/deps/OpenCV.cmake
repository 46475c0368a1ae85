# OpenCV 4.6 with contrib (Debian libopencv-dev): matrices, image processing, the quality
# module's SSIM. Image files go through libpng (deps/PNG.cmake); imgcodecs is only for tests and
# benchmarks, where an independent decoder checks our PNG writer. aruco (with calib3d, ~25 shared
# libraries) finds the calibration chart's and the sheet's markers in photos.
if(TARGET opencv::opencv)
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs quality calib3d aruco)
add_library(opencv::opencv INTERFACE IMPORTED GLOBAL)
target_include_directories(opencv::opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(opencv::opencv INTERFACE opencv_core opencv_imgproc opencv_quality)
add_library(opencv::imgcodecs INTERFACE IMPORTED GLOBAL)
target_link_libraries(opencv::imgcodecs INTERFACE opencv::opencv opencv_imgcodecs)
add_library(opencv::aruco INTERFACE IMPORTED GLOBAL)
target_link_libraries(opencv::aruco INTERFACE opencv::opencv opencv_aruco opencv_calib3d)
