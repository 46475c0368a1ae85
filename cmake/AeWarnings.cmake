# SPDX-License-Identifier: GPL-2.0-or-later
# Warnings for our own code only (third-party headers are included as SYSTEM by their imported targets).
add_library(ae_warnings INTERFACE)
target_compile_options(ae_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
   -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough>)
if(AE_WARNINGS_AS_ERRORS)
  target_compile_options(ae_warnings INTERFACE -Werror)
endif()
add_library(ae_warnings_iface INTERFACE)

if(AE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
