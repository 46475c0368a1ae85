if(TARGET Threads::Threads)
  return()
endif()
find_package(Threads REQUIRED)
