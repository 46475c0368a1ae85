# libjpeg-turbo (Debian libjpeg-dev): phone photos of the calibration chart and of prints are
# JPEG files; read (and, for the synthetic test photos, written) directly, like PNG, rather than
# through OpenCV's imgcodecs and its ~140 shared libraries.
if(TARGET JPEG::JPEG)
  return()
endif()
find_package(JPEG REQUIRED)
