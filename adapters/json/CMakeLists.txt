# castel::json reads and writes the curve document of DESIGN.md with nlohmann_json.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB CASTEL_JSON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
castel_add_library(json ${CASTEL_JSON_SOURCES})
target_link_libraries(castel_json PUBLIC castel::kernel PRIVATE nlohmann_json::nlohmann_json)
