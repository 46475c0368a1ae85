# pugixml (Debian libpugixml-dev): the markup of VTK XML PolyData and InVesalius' property lists.
if(TARGET pugixml::pugixml)
  return()
endif()
find_package(pugixml REQUIRED)
