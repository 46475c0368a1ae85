# nlohmann/json (Debian nlohmann-json3-dev): report.json, JSON lines logs, control API bodies.
if(TARGET nlohmann_json::nlohmann_json)
  return()
endif()
find_package(nlohmann_json 3.10 REQUIRED)
