# CLI11 (Debian libcli11-dev): subcommands, --help on each, validation messages.
if(TARGET CLI11::CLI11)
  return()
endif()
find_package(CLI11 2 REQUIRED)
