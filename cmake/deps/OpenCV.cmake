# OpenCV 4.6 with contrib (Debian libopencv-dev): image I/O, metrics, the quality module's SSIM.
if(TARGET opencv::opencv)
  return()
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs quality)
add_library(opencv::opencv INTERFACE IMPORTED GLOBAL)
target_include_directories(opencv::opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(opencv::opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs opencv_quality)
