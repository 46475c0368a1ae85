# libharu (Debian libhpdf-dev): PDF with DeviceCMYK raw images, Flate, base-14 fonts.
if(TARGET hpdf::hpdf)
  return()
endif()
find_path(HPDF_INCLUDE_DIR hpdf.h REQUIRED)
find_library(HPDF_LIB hpdf REQUIRED)
add_library(hpdf::hpdf INTERFACE IMPORTED GLOBAL)
target_include_directories(hpdf::hpdf SYSTEM INTERFACE ${HPDF_INCLUDE_DIR})
target_link_libraries(hpdf::hpdf INTERFACE ${HPDF_LIB})
